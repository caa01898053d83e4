// oracle: povray
#version 3.7;
#declare A = array[3];
#declare A[1] = 5;
#debug concat(str(defined(A[0]),0,0), " ", str(defined(A[1]),0,0), "\n")
#ifdef (A[1]) #debug "A1 set\n" #end
#ifndef (A[2]) #debug "A2 unset\n" #end
