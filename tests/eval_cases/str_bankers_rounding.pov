// oracle: povray
#version 3.7;
#debug concat(str(2.5,0,0), " ", str(-1.5,0,0), " ", str(0.5,0,0), " ", str(1.5,0,0), " ", str(0.125,0,2), " ", str(0.375,0,2), " ", str(2.675,0,2), "\n")
