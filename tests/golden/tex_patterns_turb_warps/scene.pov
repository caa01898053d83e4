// Turbulence (octaves, omega, lambda), the cylindrical, spherical and toroidal warps, the average
// and function patterns.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <4, 3, -10> look_at <4, 3, 0> right x * 8 up y * 6 }
#declare M = color_map { [0 rgb <0.1,0.1,0.5>] [0.5 rgb <0.9,0.8,0.2>] [1 rgb <0.7,0.1,0.1>] }
#declare F = finish { ambient 1 diffuse 0 }
#macro Tile(C, R, P)
  box { <-0.95, -0.95, 0>, <0.95, 0.95, 0.1> texture { pigment { P } finish { F } } translate <2*C + 1, 5 - 2*R, 0> }
#end
Tile(0, 0, pigment { gradient x color_map { M } turbulence 0.6 octaves 1 })
Tile(1, 0, pigment { gradient x color_map { M } turbulence 0.6 octaves 6 omega 0.8 })
Tile(2, 0, pigment { gradient x color_map { M } turbulence 0.6 lambda 4 })
Tile(3, 0, pigment { marble color_map { M } turbulence <0.2, 1, 0> octaves 3 omega 0.3 lambda 1.5 scale 0.7 })
Tile(0, 1, pigment { checker rgb 1 rgb <0.2,0.3,0.7> scale 0.25 warp { cylindrical orientation z dist_exp 1 } })
Tile(1, 1, pigment { checker rgb 1 rgb <0.2,0.3,0.7> scale 0.2 warp { spherical orientation z dist_exp 0.5 } })
Tile(2, 1, pigment { checker rgb 1 rgb <0.2,0.3,0.7> scale 0.25 warp { toroidal orientation z major_radius 0.5 } })
Tile(3, 1, pigment { gradient y color_map { M } warp { turbulence 0.5 octaves 4 lambda 3 omega 0.4 } scale 0.8 })
Tile(0, 2, pigment { average pigment_map { [1 gradient x color_map { M }] [2 gradient y color_map { [0 rgb 0] [1 rgb <0,1,0>] }] } scale 0.7 })
Tile(1, 2, pigment { function { sin(x*6) * cos(y*6) * 0.5 + 0.5 } color_map { M } })
Tile(2, 2, pigment { function { min(1, sqrt(x*x + y*y)) } color_map { M } poly_wave 2 })
Tile(3, 2, pigment { agate agate_turb 0.3 color_map { M } scale 0.6 })
