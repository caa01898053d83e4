// oracle: povray
#version 3.7;
#declare A = 1;
#macro M() #local A = 2; #debug concat(str(A,0,0), "\n") #end
M()
#debug concat(str(A,0,0), "\n")
