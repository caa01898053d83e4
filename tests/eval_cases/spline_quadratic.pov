// oracle: povray
#version 3.7;
#declare Q = spline { quadratic_spline 0, <0,0,0> 1, <1,0,0> 2, <1,1,0> 3, <0,1,0> }
#debug concat(vstr(3,Q(0.5),",",0,6), " ", vstr(3,Q(1.5),",",0,6), "\n")
#debug concat(vstr(3,Q(2.5),",",0,6), " ", vstr(3,Q(1),",",0,6), "\n")
