// Bozo (default map), granite and agate with colour maps.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.5, 0> right x * 4/3 }
light_source { <-4, 6, -5> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }

plane { y, 0 pigment { bozo scale 0.5 } finish { ambient 0.2 diffuse 0.7 } }
sphere { <-1.3, 1, 0>, 0.9 pigment { granite color_map { [0 rgb <0.9,0.8,0.7>] [0.5 rgb <0.4,0.2,0.1>] [1 rgb 0] } scale 2 } }
sphere { <1.3, 1, 0>, 0.9 pigment { agate } }
