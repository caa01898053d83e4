// oracle: povray
#version 3.7;
#declare A = 1;
#debug concat(str(defined(A),0,0), " ", str(defined(Nope),0,0), "\n")
