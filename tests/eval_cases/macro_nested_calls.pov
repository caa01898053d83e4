// oracle: povray
#version 3.7;
#macro A1(X) (X+1) #end
#macro A2(X) A1(A1(X)) #end
#debug concat(str(A2(5),0,0), "\n")
