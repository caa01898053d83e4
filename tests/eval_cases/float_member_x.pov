// oracle: povray
#version 3.7;
#debug concat(str((5).x,0,0), "\n")
