// oracle: povray
#version 3.7;
#declare G = function { x + 2*y + 3*z }
#debug concat(str(G(1,1,1),0,0), " ", str(G(1,0,0),0,0), "\n")
