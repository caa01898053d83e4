// oracle: povray
#version 3.7;
#declare A = <1,2,3>;
#declare B = A * 2;
#debug concat(vstr(3,B,",",0,0), "\n")
