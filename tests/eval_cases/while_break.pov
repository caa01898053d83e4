// oracle: povray
#version 3.7;
#declare I = 0;
#while (1)
  #if (I = 3) #break #end
  #debug concat(str(I,0,0), " ")
  #declare I = I + 1;
#end
#debug concat("stopped at ", str(I,0,0), "\n")
