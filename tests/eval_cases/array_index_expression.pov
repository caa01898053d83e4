// oracle: povray
#version 3.7;
#declare A = array[5] {1, 2, 3, 4, 5};
#declare I = 2;
#debug concat(str(A[I+1],0,0), " ", str(A[I*2],0,0), "\n")
