// oracle: povray
#version 3.7;
#declare C = rgb 1 + 0.5;
#debug concat(vstr(5,C,",",0,2), "\n")
