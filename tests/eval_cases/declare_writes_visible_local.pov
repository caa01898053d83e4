// oracle: povray
#version 3.7;
#declare X1 = 1;
#macro M()
  #local X1 = 2;
  #declare X1 = 3;
  #debug concat("local ", str(X1,0,0), "\n")
#end
M()
#debug concat("global ", str(X1,0,0), "\n")
