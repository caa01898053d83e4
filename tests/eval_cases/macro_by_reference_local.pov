// oracle: povray
#version 3.7;
#macro SetL(P) #local P = 99; #end
#declare N = 1;
SetL(N)
#debug concat(str(N,0,0), "\n")
