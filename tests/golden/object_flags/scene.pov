// no_shadow, no_image (still reflected and shadowing), no_reflection, double_illuminate.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
light_source { <-5, 10, -8> color rgb 1 }
plane { y, 0 pigment { color rgb 0.7 } }
plane { z, 3 pigment { color rgb 0.2 } finish { reflection 0.6 } }
sphere { <-2, 1, 0>, 0.6 pigment { color rgb <1, 0.3, 0.3> } no_shadow }
sphere { <-0.6, 1, 0>, 0.6 pigment { color rgb <0.3, 1, 0.3> } no_image }
sphere { <0.8, 1, 0>, 0.6 pigment { color rgb <0.3, 0.3, 1> } no_reflection }
box { <1.6, 0.2, -0.05>, <2.6, 1.6, 0.05> rotate y*-30 pigment { color rgb 1 } double_illuminate }
light_source { <3, 1, 1.5> color rgb 0.8 }
