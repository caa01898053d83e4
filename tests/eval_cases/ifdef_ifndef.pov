// oracle: povray
#version 3.7;
#declare D = 1;
#ifdef (D) #debug "D yes\n" #end
#ifndef (D) #debug "D no\n" #end
#ifdef (Nope) #debug "N yes\n" #else #debug "N no\n" #end
#ifndef (Nope) #debug "N undefined\n" #end
