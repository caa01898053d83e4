// oracle: povray
#version 3.7;
#declare S = spline { 0, <0,0,0> 2, <4,4,4> }
#debug concat(vstr(3,S(0.5),",",0,3), "\n")
