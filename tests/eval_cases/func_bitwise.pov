// oracle: povray
#version 3.7;
#debug concat(str(bitwise_and(12, 10),0,0), " ", str(bitwise_or(12, 10),0,0), " ", str(bitwise_xor(12, 10),0,0), " ", str(bitwise_and(15, 7, 3),0,0), " ", str(bitwise_or(1, 2, 4),0,0), "\n")
