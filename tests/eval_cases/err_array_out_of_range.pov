#version 3.7;
#declare A = array[3];
#declare A[3] = 1;
