// oracle: povray
// pigment_pattern as a pigment's pattern (what the renderer evaluates), read
// back through a pigment function: grey value, frequency, wave form, map.
#version 3.7;
#declare Inner = pigment {
  gradient x color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0.5, 1>] }
}
#declare P = function {
  pigment {
    pigment_pattern { Inner scale 2 }
    frequency 1.5 triangle_wave
    color_map { [0 rgb 0] [0.5 rgb <1, 1, 0>] [1 rgb 1] }
  }
}
#declare N = function {
  pigment { pigment_pattern { bozo scale 0.3 } turbulence 0.2 }
}
#declare Q = array[4] { <0.3, 0.7, -1.2>, <2.5, -0.25, 0.125>, <-3, 4, 5.5>,
  <0.1, -0.2, 0.3> }
#for (J, 0, 3)
  #declare V = Q[J];
  #declare C = P(V.x, V.y, V.z);
  #debug concat(vstr(3, C, ",", 0, 6), " ", str(N(V.x, V.y, V.z).gray, 0, 6))
  #debug "\n"
#end
