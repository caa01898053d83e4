// oracle: povray
#version 3.7;
#declare R = seed(3.9);
#debug concat(str(rand(R),0,10), "\n")
