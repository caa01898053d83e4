// oracle: povray
#version 3.7;
#declare N = 1;
#macro U(P) #undef P #end
U(N)
#ifdef (N) #debug "still defined\n" #else #debug "undefined\n" #end
