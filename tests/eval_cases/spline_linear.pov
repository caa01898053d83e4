// oracle: povray
#version 3.7;
#declare S = spline { linear_spline 0, <0,0,0> 1, <1,2,3> 3, <3,0,0> }
#debug concat(vstr(3,S(0.5),",",0,3), " ", vstr(3,S(2),",",0,3), " ", vstr(3,S(-1),",",0,3), " ", vstr(3,S(5),",",0,3), "\n")
