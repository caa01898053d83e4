// oracle: povray
#version 3.7;
#declare N = spline { natural_spline 0, <0,0,0> 1, <1,0,0> 2, <1,1,0> 3, <0,1,0> }
#debug concat(vstr(3,N(0.5),",",0,6), " ", vstr(3,N(1.5),",",0,6), "\n")
#debug concat(vstr(3,N(2.5),",",0,6), " ", vstr(3,N(-1),",",0,6), "\n")
