// oracle: povray
#version 3.7;
#declare A = array[4];
#for (I, 0, 3) #declare A[I] = I*10; #end
#debug concat(str(A[0],0,0), " ", str(A[3],0,0), "\n")
