// oracle: povray
#version 3.7;
#macro Sh(I) #debug concat("[", str(I,0,0), "]") #end
#for (I, 1, 3) Sh(I) #end
#debug "\n"
