// oracle: povray
#version 3.7;
#declare F = function(a) { a * 2 }
#debug concat(str(F(3) + F(4) * 2,0,0), " ", str(F(F(F(1))),0,0), "\n")
