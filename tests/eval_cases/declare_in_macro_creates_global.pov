// oracle: povray
#version 3.7;
#macro M()
  #declare G = 42;
#end
M()
#debug concat(str(G,0,0), "\n")
