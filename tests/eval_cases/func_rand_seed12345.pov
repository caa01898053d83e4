// oracle: povray
#version 3.7;
#declare R = seed(12345);
#for (I, 1, 6) #debug concat(str(rand(R),0,10), "\n") #end
