// oracle: povray
#version 3.7;
#declare N = array[3] {"a", "b", "c"};
#for (I, 0, 2) #debug N[I] #end
#debug "\n"
