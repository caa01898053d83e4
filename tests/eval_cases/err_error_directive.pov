#version 3.7;
#debug "before\n"
#error "boom: stop here"
#debug "after\n"
