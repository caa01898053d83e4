// oracle: povray
#version 3.7;
#debug concat(str(val("abc"),0,0), " ", str(val("-.5"),0,2), "\n")
