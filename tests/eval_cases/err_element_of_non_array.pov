#version 3.7;
#declare A = 1;
#declare A[0] = 2;
