// oracle: povray
#version 3.7;
#debug concat(str(vlength(<3,4,0>),0,3), " ", vstr(3,vnormalize(<0,3,4>),",",0,3), " ", str(vdot(<1,2,3>,<4,5,6>),0,0), " ", vstr(3,vcross(x,y),",",0,0), " ", vstr(3,vcross(<1,2,3>,<4,5,6>),",",0,0), "\n")
