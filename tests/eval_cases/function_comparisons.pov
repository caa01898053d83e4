// oracle: povray
#version 3.7;
#declare F = function(a) { (a > 0) - (a < 0) }
#debug concat(str(F(5),0,0), " ", str(F(-5),0,0), " ", str(F(0),0,0), "\n")
#declare G = function(a) { select(a, -1, 0, 1) }
#debug concat(str(G(-3),0,0), " ", str(G(0),0,0), " ", str(G(2),0,0), "\n")
