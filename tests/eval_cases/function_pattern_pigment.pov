// oracle: povray
// pigment_pattern inside a pattern function: the pigment's grey value, then
// the outer pattern's modifiers; pattern functions called from functions.
#version 3.7;
#declare A = function {
  pattern {
    pigment_pattern {
      agate
      color_map { [0.3 rgb 0] [0.9 rgb <1, 0.6, 0.2>] }
      scale 0.8
    }
  }
}
#declare B = function {
  pattern {
    pigment_pattern { checker rgb <1, 0.5, 0>, rgb <0, 0, 1> }
    frequency 2 sine_wave
  }
}
#declare C = function { A(x, y, z) * 2 + B(x * 2, y, z) }
#declare D = function { pattern { function { A(x, y, z) + 0.25 } } }
#declare Q = array[3] { <0.3, 0.7, -1.2>, <2.5, -0.25, 0.125>, <-3, 4, 5.5> }
#for (J, 0, 2)
  #declare V = Q[J];
  #debug concat(str(A(V.x, V.y, V.z), 0, 6), " ", str(B(V.x, V.y, V.z), 0, 6))
  #debug concat(" ", str(C(V.x, V.y, V.z), 0, 6))
  #debug concat(" ", str(D(V.x, V.y, V.z), 0, 6), "\n")
#end
