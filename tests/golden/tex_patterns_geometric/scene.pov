// Geometric patterns, one per tile, seen flat: boxed, cylindrical, spherical, planar, square,
// triangular, brick, quilted, mandel, spiral1, spiral2 and onion with a frequency/phase.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <4, 3, -10> look_at <4, 3, 0> right x * 8 up y * 6 }
#declare M = color_map { [0 rgb <0.1,0.1,0.5>] [0.5 rgb <0.9,0.8,0.2>] [1 rgb <0.7,0.1,0.1>] }
#declare F = finish { ambient 1 diffuse 0 }
#macro Tile(C, R, P)
  box { <-0.95, -0.95, 0>, <0.95, 0.95, 0.1> texture { pigment { P } finish { F } } translate <2*C + 1, 5 - 2*R, 0> }
#end
Tile(0, 0, pigment { boxed color_map { M } scale 0.8 })
Tile(1, 0, pigment { cylindrical color_map { M } rotate 90*x scale 0.9 })
Tile(2, 0, pigment { spherical color_map { M } scale 0.9 })
Tile(3, 0, pigment { planar color_map { M } rotate 90*z scale 0.9 })
Tile(0, 1, pigment { square rgb <1,0,0> rgb <0,1,0> rgb <0,0,1> rgb 1 rotate -90*x scale 0.4 })
Tile(1, 1, pigment { triangular rgb <1,0,0> rgb <0,1,0> rgb <0,0,1> rgb 1 rgb 0.5 rgb 0 rotate -90*x scale 0.4 })
Tile(2, 1, pigment { brick rgb 0.8 rgb <0.6,0.2,0.1> brick_size <0.5, 0.2, 0.3> mortar 0.05 })
Tile(3, 1, pigment { quilted control0 0.2 control1 0.8 color_map { M } scale 0.5 })
Tile(0, 2, pigment { mandel 40 color_map { M } scale 0.6 translate -0.3*x })
Tile(1, 2, pigment { spiral1 3 color_map { M } rotate 90*x })
Tile(2, 2, pigment { spiral2 4 color_map { M } rotate 90*x })
Tile(3, 2, pigment { onion color_map { M } frequency 2 phase 0.25 scale 0.8 })
