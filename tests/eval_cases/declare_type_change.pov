// oracle: povray
#version 3.7;
#declare A = 2;
#declare A = <1,2,3>;
#debug concat(vstr(3,A,",",0,6), "\n")
#declare A = "now a string";
#debug concat(A, "\n")
#declare A = rgb <0.1,0.2,0.3>;
#debug concat(vstr(5,A,",",0,6), "\n")
