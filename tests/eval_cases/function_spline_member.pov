// oracle: povray
// Splines called inside functions: S(x).y, with function { spline } and
// the spline's kinds.
#version 3.7;
#declare S = function {
  spline {
    cubic_spline
    -0.001, <0, 0, 0>
    0.25, <0.25, 0.5, 0>
    0.5, <0.5, 0.1, 0>
    0.75, <0.75, 0.9, 0>
    1.001, <1, 0, 0>
  }
}
#declare L = function {
  spline { linear_spline 0, <0, 1, 2> 1, <3, 5, 7> 2, <0, 0, 1> }
}
#declare N = function {
  spline { natural_spline 0, <0, 1> 1, <3, 5> 2, <0, 0> 3, <1, 1> }
}
#declare F = function { S(x).y + L(x * 2).z * 0.5 }
#declare G = function { N(x).x - N(y).y }
#for (T, -0.2, 1.6, 0.15)
  #debug concat(str(S(T).y, 0, 6), " ", str(F(T, 0, 0), 0, 6))
  #debug concat(" ", str(G(T, T + 0.5, 0), 0, 6), "\n")
#end
