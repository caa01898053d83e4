#version 3.7;
#macro Out(P) #declare P = 5; #end
Out(Undefd)
