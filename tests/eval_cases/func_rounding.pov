// oracle: povray
#version 3.7;
#debug concat(str(int(-2.7),0,0), " ", str(int(2.7),0,0), " ", str(floor(-2.7),0,0), " ", str(ceil(-2.7),0,0), " ", str(floor(2.2),0,0), " ", str(ceil(2.2),0,0), "\n")
