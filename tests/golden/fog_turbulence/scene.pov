// Constant and ground fog with turbulence (octaves, omega, lambda, turb_depth).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 1, 0> right x * 4/3 }
light_source { <-4, 8, -6> color rgb 1 }
background { color rgb <0.2, 0.3, 0.6> }
plane { y, 0 pigment { checker rgb 0.9 rgb <0.3, 0.2, 0.1> } }
sphere { <-1.5, 1, 2>, 1 pigment { rgb <0.9, 0.2, 0.1> } }
sphere { <1.5, 1, 6>, 1 pigment { rgb <0.1, 0.7, 0.2> } }
fog { distance 10 color rgb <0.6, 0.6, 0.7> turbulence <1.5, 0.8, 1.5> turb_depth 1.2 octaves 4 omega 0.6 lambda 2.5 }
fog { fog_type 2 distance 4 color rgb <0.9, 0.6, 0.3> fog_offset 0.1 fog_alt 0.3 turbulence 2 }
