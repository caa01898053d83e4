// oracle: povray
#version 3.7;
#warning "this is a warning"
#debug "debug text\n"
