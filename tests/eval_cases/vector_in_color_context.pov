// oracle: povray
#version 3.7;
#declare C = rgb <0.2, 0.4, 0.6>;
#declare D = C + <1,1,1>;
#debug concat(vstr(5,D,",",0,1), "\n")
