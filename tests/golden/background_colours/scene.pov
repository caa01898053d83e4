// Background colour with transmit (premultiplied in 3.7), colour promotion of a bare float, and rgbt.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
light_source { <-5, 10, -8> color rgb 1 }
background { color rgbt <0.2, 0.6, 1, 0.25> }
sphere { <-1.5, 1, 0>, 0.8 pigment { color 0.5 } }
sphere { <0, 1, 0>, 0.8 pigment { color rgb <1, 0.5, 0> transmit 0.5 } }
sphere { <1.5, 1, 0>, 0.8 pigment { color red 1 green 0.8 blue 0.2 } }
