// Red, green and blue lights: coloured shadows add up.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
plane { y, 0 pigment { color rgb 1 } }
cylinder { <0, 0, 0>, <0, 1.5, 0>, 0.3 pigment { color rgb 1 } }
light_source { <-3, 5, -3> color rgb <1, 0, 0> }
light_source { <3, 5, -3> color rgb <0, 1, 0> }
light_source { <0, 5, 3> color rgb <0, 0, 1> }
