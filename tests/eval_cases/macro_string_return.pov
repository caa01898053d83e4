// oracle: povray
#version 3.7;
#macro Name(I) concat("item", str(I,0,0)) #end
#debug concat(Name(3), "\n")
