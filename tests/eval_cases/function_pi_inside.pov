// oracle: povray
#version 3.7;
#declare F = function(a) { a * pi }
#debug concat(str(F(2),0,6), "\n")
