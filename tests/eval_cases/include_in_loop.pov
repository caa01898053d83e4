// oracle: povray
#version 3.7;
#declare Count = 0;
#for (I, 1, 4) #include "helper_counter.inc" #end
#debug concat(str(Count,0,0), "\n")
