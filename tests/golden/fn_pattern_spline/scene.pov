// Pattern functions (`function { pattern { ... } }`, with pigment_pattern and warps inside),
// pigment_pattern as a pigment's and a normal's pattern, and a spline called inside a function.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5> look_at <0, 0.8, 0> right x * 4/3 }
light_source { <-4, 6, -5> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
#declare A = function {
  pattern { pigment_pattern { agate color_map { [0.3 rgb 0] [0.9 rgb 1] } scale 0.6 } }
}
#declare W = function { pattern { wood turbulence 0.2 warp { repeat x * 0.5 flip y } scale 0.3 } }
#declare S = function {
  spline { cubic_spline -0.5, <0, 0, 0> 0, <0, 0.2, 0> 0.5, <0, 0.9, 0> 1, <0, 0.4, 0> 1.5, <0, 0, 0> }
}
plane { z, 2
  pigment { function { A(x, y, z) * 0.6 + 0.4 * S(x * 0.25 - floor(x * 0.25)).y }
    color_map { [0 rgb <0.1, 0.2, 0.6>] [1 rgb <1, 0.9, 0.3>] } }
  finish { ambient 0.4 }
}
sphere { <-1.4, 0.9, 0>, 0.9
  pigment { function { W(x, y, z) } color_map { [0 rgb <0.5, 0.25, 0.1>] [1 rgb <0.9, 0.7, 0.4>] } }
  normal { pigment_pattern { checker rgb 0, rgb 1 scale 0.25 } 0.8 }
}
box { <0.5, 0.2, -0.5>, <2.2, 1.9, 0>
  pigment {
    pigment_pattern { gradient x color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0.5, 1>] } scale 0.7 }
    turbulence 0.3 frequency 2 sine_wave
    color_map { [0 rgb <0.2, 0.6, 0.2>] [1 rgb <1, 1, 0.8>] }
  }
  finish { ambient 0.6 diffuse 0.4 }
}
plane { y, 0 pigment { rgb 0.7 } }
