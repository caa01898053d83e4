// oracle: povray
#version 3.7;
#macro M() #debug "first\n" #end
M()
#macro M() #debug "second\n" #end
M()
