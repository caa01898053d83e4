// oracle: povray
#version 3.7;
#debug concat(str(abs(-3.5),0,2), " ", str(sqrt(2),0,10), " ", str(pow(2,10),0,0), " ", str(pow(2,-1),0,3), " ", str(pow(-8,1/3),0,3), "\n")
