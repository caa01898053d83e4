// oracle: povray
#version 3.7;
#declare F = function(a, b) { pow(a, b) + mod(a, b) }
#debug concat(str(F(2, 3),0,0), "\n")
