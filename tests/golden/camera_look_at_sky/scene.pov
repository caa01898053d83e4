// A perspective camera with look_at, angle and a tilted sky vector.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
light_source { <-5, 10, -8> color rgb 1 }
plane { y, 0 pigment { checker color rgb 1 color rgb <0.3, 0.5, 0.8> } }
sphere { <0, 1, 0>, 1 pigment { color rgb <1, 0.5, 0.1> } }
box { <1.5, 0, -0.5>, <2.5, 1, 0.5> pigment { color rgb <0.2, 0.8, 0.3> } }
camera { location <3, 4, -5> look_at <0, 0.5, 0> angle 60 sky <0.3, 1, 0> right x*4/3 }
