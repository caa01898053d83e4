#version 3.7;
#warning "careful now"
#debug "after\n"
