// oracle: povray
#version 3.7;
#declare R = seed(0);
#debug concat(str(rand(R),0,10), " ", str(rand(R),0,10), " ", str(rand(R),0,10), "\n")
