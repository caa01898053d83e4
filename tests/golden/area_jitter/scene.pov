// A jittered 6x6 area light: each position moves by up to half a cell (whitted's jitter is
// deterministic; POV-Ray's is random, so the two match only statistically).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.6, 0> angle 50 right x*4/3 }
light_source { <-1, 5, -1> color rgb 1 area_light <3, 0, 0>, <0, 0, 3>, 6, 6 adaptive 1 jitter }
plane { y, 0 pigment { color rgb 1 } }
box { <-1.2, 0, -0.4>, <-0.4, 1.3, 0.4> pigment { color rgb <1, 0.5, 0.3> } }
sphere { <1, 0.7, 0>, 0.7 pigment { color rgb <0.5, 0.7, 1> } }
