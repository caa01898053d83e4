// oracle: povray
#version 3.7;
#include "helper_values.inc"
#ifdef (Helper_Local) #debug "local kept\n" #else #debug "local gone\n" #end
