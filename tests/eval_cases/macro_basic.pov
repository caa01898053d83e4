// oracle: povray
#version 3.7;
#macro Add(A, B) #debug concat(str(A+B,0,0), "\n") #end
Add(1, 2)
Add(10, -4)
