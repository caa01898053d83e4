#version 3.7;
#declare A = 1/0;
#debug "continues\n"
