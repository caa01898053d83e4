// Lights with fade_distance and fade_power 1 and 2 over a long floor.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
plane { y, 0 pigment { color rgb 1 } }
light_source { <-2, 1, 0> color rgb <1, 0.5, 0.2> fade_distance 1 fade_power 1 }
light_source { <2, 1, 0> color rgb <0.2, 0.5, 1> fade_distance 1.5 fade_power 2 }
sphere { <0, 0.5, 1>, 0.5 pigment { color rgb 1 } }
