// oracle: povray
#version 3.7;
#macro Loop() #for (K, 1, 2) #end #end
Loop()
#ifdef (K) #debug "K leaked\n" #else #debug "K local\n" #end
