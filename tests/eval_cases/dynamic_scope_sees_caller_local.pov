// oracle: povray
#version 3.7;
#macro Inner() #debug concat("sees ", str(Loc,0,0), "\n") #end
#macro Outer() #local Loc = 9; Inner() #end
Outer()
