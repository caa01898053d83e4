// oracle: povray
#version 3.7;
#macro Sx(A)
#switch (A)
#case (1) #debug "c1\n"
#break
#range (2,3) #debug "r23\n"
#case (3) #debug "c3\n"
#break
#end
#end
Sx(1) Sx(2) Sx(3) Sx(4)
