// A parallel light and a cylindrical light.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
plane { y, 0 pigment { color rgb 1 } }
sphere { <-1.2, 1, 0>, 0.8 pigment { color rgb <1, 0.5, 0.3> } }
sphere { <1.2, 1, 0>, 0.8 pigment { color rgb <0.3, 0.6, 1> } }
light_source { <-10, 10, -10> color rgb 0.6 parallel point_at <0, 0, 0> }
light_source { <2, 5, 0> color rgb <1, 1, 0.6> cylinder point_at <1.2, 0, 0> radius 0.6 falloff 1.2 tightness 2 }
