// Shadows through filtering and transmitting objects are tinted; ior does not bend shadows.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
light_source { <0, 8, -3> color rgb 1 }
plane { y, 0 pigment { color rgb 1 } }
box { <-2.5, 1, -0.5>, <-1.5, 1.1, 0.5> pigment { color rgbf <1, 0.5, 0, 0.6> } }
box { <-0.5, 1, -0.5>, <0.5, 1.1, 0.5> pigment { color rgbt <1, 0.5, 0, 0.6> } }
sphere { <2, 1.2, 0>, 0.6 pigment { color rgbf <0.2, 0.6, 1, 0.8> } interior { ior 1.5 } }
