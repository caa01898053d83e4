// A sky_sphere with patterned pigments, and repeat/turbulence warps.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.5, 0> right x * 4/3 }
light_source { <-4, 6, -5> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }

sky_sphere { pigment { gradient y color_map { [0 rgb <0.8,0.8,1>] [1 rgb <0.1,0.2,0.7>] } } pigment { bozo color_map { [0.5 rgbt <1,1,1,1>] [0.8 rgb 1] } scale 0.2 } }
plane { y, 0 pigment { hexagon rgb <0.8,0.2,0.2> rgb <0.9,0.9,0.9> rgb <0.2,0.2,0.7> scale 0.4 warp { turbulence 0.3 octaves 3 } } }
sphere { <0, 1, 0>, 1 pigment { radial frequency 6 color_map { [0 rgb <1,0.5,0>] [0.5 rgb <0,0.3,0.9>] [1 rgb <1,0.5,0>] } warp { repeat x * 0.5 flip x } rotate 30*x } finish { phong 0.5 } }
