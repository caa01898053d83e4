// A sphere on a checkered plane with one point light: shadows and the default checker colours.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
light_source { <-5, 10, -8> color rgb 1 }
plane { y, 0 pigment { checker } }
sphere { <0, 1, 0>, 1 pigment { color rgb <1, 0.4, 0.1> } }
