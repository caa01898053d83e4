// oracle: povray
#version 3.7;
#macro Fill(Arr) #local I = 0; #while (I < 3) #declare Arr[I] = I*I; #local I = I + 1; #end #end
#declare A = array[3];
Fill(A)
#debug concat(str(A[0],0,0), " ", str(A[1],0,0), " ", str(A[2],0,0), "\n")
