// oracle: povray
#version 3.7;
#declare A = 1;
#undef A
#ifdef (A) #debug "defined\n" #else #debug "undefined\n" #end
#declare A = 2;
#debug concat(str(A,0,0), "\n")
