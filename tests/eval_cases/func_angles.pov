// oracle: povray
#version 3.7;
#debug concat(str(radians(180),0,6), " ", str(degrees(pi/2),0,6), "\n")
