// oracle: povray
#version 3.7;
#if (1e-11) #debug "tiny true\n" #else #debug "tiny false\n" #end
#if (1e-9) #debug "small true\n" #else #debug "small false\n" #end
#if (-0.5) #debug "neg true\n" #end
