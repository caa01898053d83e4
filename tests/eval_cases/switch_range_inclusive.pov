// oracle: povray
#version 3.7;
#for (I, 0, 4)
#switch (I)
#range (1, 3) #debug concat(str(I,0,0), " in\n")
#break
#else #debug concat(str(I,0,0), " out\n")
#end
#end
