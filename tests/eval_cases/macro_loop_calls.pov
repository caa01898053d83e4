// oracle: povray
#version 3.7;
#macro P(I) #debug str(I,0,0) #end
#for (K, 1, 5) P(K) #end
#debug "\n"
