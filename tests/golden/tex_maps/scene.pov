// A pigment_map with nested patterns and a texture_map with normals.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.5, 0> right x * 4/3 }
light_source { <-4, 6, -5> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }

plane { y, 0 pigment { checker pigment { bozo color_map { [0 rgb <1,0.8,0.6>] [1 rgb <0.5,0.3,0.2>] } scale 0.3 } pigment { rgb <0.2,0.3,0.6> } } }
sphere { <-1.3, 1, 0>, 0.9 pigment { gradient y pigment_map { [0.2 rgb <1,0,0>] [0.5 leopard color_map { [0 rgb 0] [1 rgb 1] } scale 0.1] [0.8 spotted scale 0.2] } scale 2 translate -y } }
sphere { <1.3, 1, 0>, 0.9 texture { gradient y texture_map { [0.3 pigment { rgb <0.9,0.9,0.2> } normal { bumps 1 scale 0.1 } finish { phong 0.9 }] [0.6 pigment { onion color_map { [0 rgb <0,0.5,0>] [1 rgb <0.5,1,0.5>] } scale 0.2 } finish { ambient 0.3 }] } scale 1.8 translate <0, 0.1, 0> } }
