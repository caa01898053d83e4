// Intersection and difference, with textures on the children and the parent.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
light_source { <-5, 10, -8> color rgb 1 }
light_source { <5, 5, -5> color rgb 0.4 }
plane { y, 0 pigment { color rgb 0.75 } }
intersection {
  box { -0.8, 0.8 }
  sphere { 0, 1.05 pigment { color rgb <0.2, 0.8, 0.3> } }
  pigment { color rgb <0.9, 0.4, 0.1> }
  rotate <20, 30, 0> translate <-1.4, 1, 0>
}
difference {
  sphere { 0, 1 }
  cylinder { <0, 0, -2>, <0, 0, 2>, 0.45 }
  cylinder { <-2, 0, 0>, <2, 0, 0>, 0.45 pigment { color rgb <1, 1, 0.2> } }
  pigment { color rgb <0.3, 0.4, 1> }
  rotate y*35 translate <1.4, 1, 0>
}
