// oracle: povray
#version 3.7;
#macro Sw(A)
#switch (A)
#case (1) #debug "case1\n"
#case (2) #debug "case2\n"
#else #debug "else\n"
#end
#end
Sw(1) Sw(2) Sw(3)
