// oracle: povray
#version 3.7;
#declare A = 1/0;
#if (A > 1e300) #debug "huge\n" #else #debug "small\n" #end
