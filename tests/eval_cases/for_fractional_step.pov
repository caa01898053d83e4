// oracle: povray
#version 3.7;
#for (J, 0, 1, 0.25)
  #debug concat(str(J,0,2), " ")
#end
#debug "\n"
