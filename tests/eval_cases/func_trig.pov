// oracle: povray
#version 3.7;
#debug concat(str(sin(pi/6),0,6), " ", str(cos(pi/3),0,6), " ", str(tan(pi/4),0,6), " ", str(asin(0.5),0,6), " ", str(acos(0.5),0,6), " ", str(atan(1),0,6), " ", str(atan2(1,0),0,6), " ", str(atan2(-1,-1),0,6), "\n")
