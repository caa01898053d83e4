// oracle: povray
#version 3.7;
#declare A = array[2][3] { {1,2,3}, {4,5,6} };
#debug concat(str(A[0][0],0,0), " ", str(A[0][2],0,0), " ", str(A[1][0],0,0), " ", str(A[1][2],0,0), "\n")
