// oracle: povray
#version 3.7;
#declare A = <1,2,3,4>;
#declare B = <1,2,3,4,5>;
#debug concat(vstr(4,A,",",0,0), " ", vstr(5,B,",",0,0), " ", vstr(5,A + B,",",0,0), "\n")
