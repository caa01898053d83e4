// oracle: povray
#version 3.7;
#debug concat(str(1e15,0,0), " ", str(1e-7,0,10), " ", str(123456789.123,0,3), " ", str(-0.0001,0,2), "\n")
