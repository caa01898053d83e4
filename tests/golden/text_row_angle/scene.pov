// A row of letters in timrom.ttf (curved and straight walls, holes, kerned pairs) seen at an angle.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <1.8, 1.1, -3.2> look_at <1.8, 0.3, 0> angle 55 }
light_source { <-3, 6, -8> color rgb 1 }
light_source { <6, 3, -4> color rgb 0.4 }
plane { y, -0.3 pigment { checker rgb 0.8 rgb 0.5 } }
text { ttf "timrom.ttf" "AVWay g&%Bo" 0.3, 0
  pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.6 }
  rotate <15, -30, 0>
  translate <0.2, 0, 0>
}
