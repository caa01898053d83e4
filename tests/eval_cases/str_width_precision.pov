// oracle: povray
#version 3.7;
#debug concat(str(5,3,0), " ", str(5,-3,0), " ", str(1.5,0,-1), " ", str(3.14159,0,2), " ", str(3.14159,8,3), " ", str(-3.14159,-9,3), "\n")
