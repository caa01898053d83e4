// oracle: povray
#version 3.7;
#declare A = array[3] {1, 2, 3};
#debug concat(str(A[1.9],0,0), " ", str(A[0.2],0,0), "\n")
