// `optional` macro parameters (POV-Ray 3.8 syntax, accepted here): a parameter left out is undefined.
#version 3.7;
#macro M(A, optional B)
  #ifdef (B) #debug concat("B=", str(B,0,0), "\n") #else #debug "no B\n" #end
#end
M(1, 2)

M(1)
