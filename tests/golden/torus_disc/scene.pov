// A torus in the XZ plane, a tilted torus, and discs with and without holes.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
light_source { <-5, 10, -8> color rgb 1 }
plane { y, 0 pigment { color rgb 0.7 } }
torus { 1, 0.3 translate <-1.3, 0.3, 0> pigment { color rgb <0.9, 0.5, 0.1> } finish { phong 0.7 } }
torus { 0.6, 0.2 rotate x*70 translate <1.4, 1.1, 0> pigment { color rgb <0.1, 0.6, 0.9> } }
disc { <0, 0.01, -2>, y, 0.8, 0.4 pigment { color rgb <1, 0.2, 0.2> } }
disc { <0, 1.5, 1>, <0, 0.3, -1>, 0.7 pigment { color rgb <0.2, 1, 0.2> } }
