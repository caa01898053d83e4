// oracle: povray
#version 3.7;
#switch (7)
#case (1) #debug "one\n"
#break
#end
#debug "after\n"
