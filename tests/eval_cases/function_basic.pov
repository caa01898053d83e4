// oracle: povray
#version 3.7;
#declare F = function(x, y) { x*y + 1 }
#debug concat(str(F(2,3),0,0), " ", str(F(-1,4),0,0), "\n")
