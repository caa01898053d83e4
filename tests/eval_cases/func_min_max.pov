// oracle: povray
#version 3.7;
#debug concat(str(min(3,1,2),0,0), " ", str(max(3,1,2),0,0), " ", str(min(5),0,0), " ", str(max(-1,-2),0,0), " ", str(min(1,2,3,4,5,-6),0,0), "\n")
