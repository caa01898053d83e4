#version 3.7;
#for (I, 1, 3, 0)
#end
