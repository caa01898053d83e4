// oracle: povray
#version 3.7;
#declare F = function(a) { sin(a)*sin(a) + cos(a)*cos(a) }
#debug concat(str(F(0.7),0,6), "\n")
#declare H = function(a, b) { max(a, b) - min(a, b) + abs(a) }
#debug concat(str(H(-2, 5),0,0), "\n")
