// oracle: povray
#version 3.7;
#for (I, 1, 10) #if (I = 2) #declare I = 8; #end #debug str(I,0,0) #end
#debug "\n"
