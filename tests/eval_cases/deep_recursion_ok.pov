// oracle: povray
#version 3.7;
#macro Count(N) #if (N > 0) Count(N-1) #end #end
Count(90)
#debug "ok\n"
