// oracle: povray
#version 3.7;
#declare F = function(a) { select(a - 1, 20, 20, 10) }
#debug concat(str(F(2),0,0), " ", str(F(0),0,0), "\n")
