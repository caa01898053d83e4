// oracle: povray
#version 3.7;
#debug concat(str((3 < 2 < 1),0,0), " ", str((1 < 2 < 3),0,0), " ", str((1 = 1 = 1),0,0), "\n")
