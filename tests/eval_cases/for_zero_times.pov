// oracle: povray
#version 3.7;
#for (J, 5, 1)
  #debug "never\n"
#end
#debug concat("J=", str(J,0,0), "\n")
