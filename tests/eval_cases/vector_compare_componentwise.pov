// oracle: povray
#version 3.7;
#debug concat(vstr(3,(<1,2,3> = <1,0,3>),",",0,0), " ", vstr(3,(<1,2,3> < 2),",",0,0), "\n")
