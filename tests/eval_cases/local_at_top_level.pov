// oracle: povray
#version 3.7;
#local T = 7;
#debug concat(str(T,0,0), "\n")
#declare T = 8;
#debug concat(str(T,0,0), "\n")
