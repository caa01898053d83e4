// oracle: povray
#version 3.7;
#macro Mid(P, Q) ((P+Q)/2) #end
#debug concat(vstr(3,Mid(<0,0,0>, <2,4,6>),",",0,6), "\n")
