// oracle: povray
// functions.inc's noise internals: f_noise3d (the scene's noise generator),
// f_snoise3d, and f_noise_generator with an explicit generator.
#version 3.7;
global_settings { assumed_gamma 1 noise_generator 3 }
#include "functions.inc"
#declare F = function { f_noise3d(x * 2, y, z) * 0.5 + f_snoise3d(x, y, z) }
#declare Q = array[3] { <0.3, 0.7, -1.2>, <2.5, -0.25, 0.125>, <-3, 4, 5.5> }
#for (J, 0, 2)
  #declare V = Q[J];
  #debug concat(str(f_noise3d(V.x, V.y, V.z), 0, 9), " ")
  #debug concat(str(F(V.x, V.y, V.z), 0, 9))
  #for (G, 1, 3)
    #debug concat(" ", str(f_noise_generator(V.x, V.y, V.z, G), 0, 9))
  #end
  #debug "\n"
#end
