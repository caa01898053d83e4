// Marble and wood with turbulence, crackle and a black_hole warp.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.5, 0> right x * 4/3 }
light_source { <-4, 6, -5> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }

plane { y, 0 pigment { crackle color_map { [0 rgb 0] [0.05 rgb 0.9] [1 rgb <0.6,0.7,0.9>] } scale 0.6 } }
sphere { <-1.3, 1, 0>, 0.9 pigment { marble turbulence 0.8 color_map { [0 rgb 1] [0.8 rgb <0.2,0.3,0.6>] [1 rgb 0] } scale 0.7 } }
sphere { <1.3, 1, 0>, 0.9 pigment { wood turbulence <0.1, 0.3, 0.1> octaves 4 lambda 2.5 omega 0.6 scale 0.3 rotate <10, 30, 0> } }
box { <-0.4, 0, -1.6>, <0.4, 0.8, -0.8> pigment { gradient x color_map { [0 rgb <1,0,0>] [0.5 rgb <1,1,0>] [1 rgb <0,0,1>] } warp { black_hole <0, 0.4, 0>, 0.6 strength 2 } } }
