// oracle: povray
#version 3.7;
#declare N = 0;
#for (A, 0, 1, 0.1) #declare N = N + 1; #end
#debug concat(str(N,0,0), "\n")
