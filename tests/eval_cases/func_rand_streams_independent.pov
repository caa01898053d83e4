// oracle: povray
#version 3.7;
#declare A = seed(7);
#declare B = seed(7);
#debug concat(str(A,0,0), " ", str(B,0,0), " ", str(rand(A),0,8), " ", str(rand(A),0,8), " ", str(rand(B),0,8), "\n")
