#version 3.7;
#macro Bad(A)
  #declare B = A / Nope;
#end
Bad(1)
