// oracle: povray
#version 3.7;
#declare A = 5;
#debug concat(str((A > 3 ? 1 : 2),0,0), " ", str((A < 3 ? 1 : 2),0,0), " ", str((0 ? 1 : 0 ? 2 : 3),0,0), "\n")
