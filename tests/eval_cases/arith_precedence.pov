// oracle: povray
#version 3.7;
#debug concat(str(1+2*3,0,0), " ", str((1+2)*3,0,0), " ", str(10-4-3,0,0), " ", str(2*3/4,0,3), " ", str(-2*3,0,0), " ", str(-(2+3),0,0), "\n")
