// oracle: povray
#version 3.7;
#macro M()
  #local L = 5;
  #debug concat("inside ", str(L,0,0), "\n")
#end
M()
#ifdef (L) #debug "L leaked\n" #else #debug "L gone\n" #end
