// oracle: povray
#version 3.7;
#if (now > 9000) #debug "after 2024\n" #end
