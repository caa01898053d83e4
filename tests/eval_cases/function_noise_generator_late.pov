// oracle: povray
// A function declared before global_settings { noise_generator } uses the
// generator current when it is called, in the scene language and in a
// pigment function.
#version 3.7;
#include "functions.inc"
#declare N = function { f_noise3d(x, y, z) * 2 }
#declare V = <0.3, 0.7, -1.2>;
#debug concat(str(N(V.x, V.y, V.z), 0, 9), "\n")
global_settings { assumed_gamma 1 noise_generator 1 }
#declare P = function { pigment { function { N(x, y, z) * 0.5 } } }
#debug concat(str(N(V.x, V.y, V.z), 0, 9), " ")
#debug concat(str(P(V.x, V.y, V.z).red, 0, 6), "\n")
