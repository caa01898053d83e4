#version 3.7;
#declare A = array[2];
#declare A[5] = 1;
