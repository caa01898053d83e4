// oracle: povray
// math.inc's gradient macros on a pattern function (as func_gradient.pov
// uses them), and functions.inc's f_r and f_sphere.
#version 3.7;
#include "functions.inc"
#include "math.inc"
#declare T = function {
  pattern { pigment_pattern { granite color_map { [0 rgb 0] [1 rgb 1] } } }
}
#declare G = fn_Gradient(T)
#declare D = fn_Gradient_Directional(T, <1, 1, 0>)
#declare R = function { f_r(x, y, z) * 0.5 + f_sphere(x, y, z, 0.25) }
#declare Q = array[3] { <0.3, 0.7, -1.2>, <2.5, -0.25, 0.125>, <-3, 4, 5.5> }
#for (J, 0, 2)
  #declare V = Q[J];
  #debug concat(str(G(V.x, V.y, V.z), 0, 2), " ", str(D(V.x, V.y, V.z), 0, 2))
  #debug concat(" ", vstr(3, vGradient(T, V), ",", 0, 2))
  #debug concat(" ", str(R(V.x, V.y, V.z), 0, 9), "\n")
#end
