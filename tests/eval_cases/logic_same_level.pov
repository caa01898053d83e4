// oracle: povray
#version 3.7;
#debug concat(str((1 | 0 & 0),0,0), " ", str((0 & 0 | 1),0,0), " ", str((1 & 1),0,0), " ", str((0 | 0),0,0), " ", str((2 & 3),0,0), "\n")
