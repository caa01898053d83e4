// oracle: povray
#version 3.7;
#debug concat(vstr(3,vrotate(y, <90,0,0>),",",0,4), " ", vstr(3,vrotate(x, <0,90,0>),",",0,4), " ", vstr(3,vrotate(x, <0,0,90>),",",0,4), "\n")
#debug concat(vstr(3,vrotate(<1,2,3>, <30,45,60>),",",0,6), "\n")
