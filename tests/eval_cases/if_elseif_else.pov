// oracle: povray
#version 3.7;
#macro T(A)
#if (A < 0) #debug "neg\n"
#elseif (A = 0) #debug "zero\n"
#elseif (A < 10) #debug "small\n"
#else #debug "big\n"
#end
#end
T(-1) T(0) T(5) T(50)
