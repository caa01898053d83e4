// oracle: povray
#version 3.7;
#debug concat(str(vlength(1),0,6), " ", str(vdot(<1,2>, <3,4>),0,0), "\n")
