// oracle: povray
#version 3.7;
#for (J, 5, 1, -2)
  #debug concat(str(J,0,0), " ")
#end
#debug concat("after ", str(J,0,0), "\n")
