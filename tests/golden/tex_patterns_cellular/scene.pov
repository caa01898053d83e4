// Cellular and noise patterns as pigments: cells, crackle (form, metric, offset, solid), leopard,
// bumps, dents, wrinkles, ripples and waves, each with a colour map.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <4, 3, -10> look_at <4, 3, 0> right x * 8 up y * 6 }
#declare M = color_map { [0 rgb <0.1,0.1,0.5>] [0.5 rgb <0.9,0.8,0.2>] [1 rgb <0.7,0.1,0.1>] }
#declare F = finish { ambient 1 diffuse 0 }
#macro Tile(C, R, P)
  box { <-0.95, -0.95, 0>, <0.95, 0.95, 0.1> texture { pigment { P } finish { F } } translate <2*C + 1, 5 - 2*R, 0> }
#end
Tile(0, 0, pigment { cells color_map { M } scale 0.3 })
Tile(1, 0, pigment { crackle color_map { M } scale 0.4 })
Tile(2, 0, pigment { crackle form <-1, 1, 0> color_map { M } scale 0.4 })
Tile(3, 0, pigment { crackle metric 1 offset 0.3 color_map { M } scale 0.4 })
Tile(0, 1, pigment { crackle solid color_map { M } scale 0.4 })
Tile(1, 1, pigment { leopard color_map { M } scale 0.15 })
Tile(2, 1, pigment { bumps color_map { M } scale 0.3 })
Tile(3, 1, pigment { dents color_map { M } scale 0.4 })
Tile(0, 2, pigment { wrinkles color_map { M } scale 0.4 })
Tile(1, 2, pigment { ripples color_map { M } frequency 3 scale 0.7 })
Tile(2, 2, pigment { waves color_map { M } scale 0.5 })
Tile(3, 2, pigment { crackle form <0, 1, 0> metric 3 color_map { M } scale 0.4 })
