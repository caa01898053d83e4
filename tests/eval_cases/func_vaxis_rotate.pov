// oracle: povray
#version 3.7;
#debug concat(vstr(3,vaxis_rotate(x, y, 90),",",0,4), " ", vstr(3,vaxis_rotate(<1,2,3>, <1,1,0>, 30),",",0,6), "\n")
