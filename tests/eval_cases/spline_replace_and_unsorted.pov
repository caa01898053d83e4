// oracle: povray
#version 3.7;
#declare S = spline { linear_spline 2, <2,2,2> 0, <0,0,0> 1, <5,5,5> 1, <1,1,1> }
#debug concat(vstr(3,S(0.5),",",0,3), " ", vstr(3,S(1.5),",",0,3), "\n")
