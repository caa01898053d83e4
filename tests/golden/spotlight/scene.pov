// Spotlights with radius, falloff and tightness, and the default point_at.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
plane { y, 0 pigment { color rgb 1 } }
plane { z, 3 pigment { color rgb 1 } }
light_source { <-2, 4, -1> color rgb 1 spotlight point_at <-2, 0, 0> radius 10 falloff 20 tightness 0 }
light_source { <0.5, 4, -1> color rgb <1, 0.6, 0.2> spotlight point_at <0.5, 0, 0.5> radius 15 falloff 25 tightness 10 }
light_source { <2.5, 2, -3> color rgb <0.3, 0.6, 1> spotlight point_at <2.5, 1, 3> radius 8 falloff 12 }
