// oracle: povray
#version 3.7;
#declare P = array[2] { <1,2,3>, <4,5,6> };
#debug concat(vstr(3,P[1],",",0,0), " ", str(P[0].y,0,0), "\n")
