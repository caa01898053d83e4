// oracle: povray
#version 3.7;
#debug concat(str(mod(-7,3),0,0), " ", str(mod(7.5,2),0,1), " ", str(mod(7,-3),0,0), " ", str(div(-7,2),0,0), " ", str(div(7,2),0,0), " ", str(div(7.9,2),0,0), "\n")
