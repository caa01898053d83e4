#version 3.7;
#declare A = 1;
#declare B = A[0];
