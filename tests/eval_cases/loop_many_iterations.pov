// oracle: povray
#version 3.7;
#declare S = 0;
#for (I, 1, 20000) #declare S = S + I; #end
#debug concat(str(S,0,0), "\n")
