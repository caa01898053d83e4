// oracle: povray
#version 3.7;
#declare S = spline { cubic_spline -1, <0,0,0> 0, <1,0,0> 1, <1,1,0> 2, <0,1,0> 3, <0,0,0> }
#debug concat(vstr(3,S(0.5),",",0,6), "\n")
#debug concat(vstr(3,S(1.5),",",0,6), "\n")
#debug concat(vstr(3,S(-2),",",0,6), " ", vstr(3,S(5),",",0,6), "\n")
