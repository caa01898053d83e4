#version 3.7;
#declare A = array[2];
#macro M(P) #end
M(A[0])
