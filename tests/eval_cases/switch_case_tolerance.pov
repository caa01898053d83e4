// oracle: povray
#version 3.7;
#switch (0.1 + 0.2)
#case (0.3) #debug "matched 0.3\n"
#break
#else #debug "no match\n"
#end
