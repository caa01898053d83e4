// Bumps, dents, wrinkles and ripples normals, and a normal_map.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.5, 0> right x * 4/3 }
light_source { <-4, 6, -5> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }

plane { y, 0 pigment { rgb 0.8 } normal { ripples 0.6 scale 0.5 } finish { phong 0.5 } }
sphere { <-1.6, 0.7, 0>, 0.7 pigment { rgb <0.9,0.3,0.2> } normal { bumps 0.8 scale 0.2 } finish { phong 0.8 phong_size 30 } }
sphere { <0, 0.7, 0>, 0.7 pigment { rgb <0.2,0.9,0.3> } normal { dents 1 scale 0.3 } finish { specular 0.6 roughness 0.02 } }
sphere { <1.6, 0.7, 0>, 0.7 pigment { rgb <0.3,0.4,0.9> } normal { wrinkles 0.7 scale 0.4 } finish { phong 0.8 } }
sphere { <0, 1.9, 1>, 0.5 pigment { rgb 0.9 } normal { gradient y normal_map { [0.3 bumps 0.8 scale 0.1] [0.7 granite 0.6 scale 0.5] } scale 0.5 } finish { phong 0.8 } }
