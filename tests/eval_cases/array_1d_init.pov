// oracle: povray
#version 3.7;
#declare A = array[3] {10, 20, 30};
#debug concat(str(A[0],0,0), " ", str(A[1],0,0), " ", str(A[2],0,0), "\n")
