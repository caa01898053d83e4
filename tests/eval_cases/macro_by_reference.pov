// oracle: povray
#version 3.7;
#macro Inc(P) #declare P = P + 1; #end
#declare N = 1;
Inc(N) Inc(N)
#debug concat(str(N,0,0), "\n")
