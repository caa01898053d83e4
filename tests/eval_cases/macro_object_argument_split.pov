// oracle: povray
// An expression ends after an object: `M(Obj -y, ...)` passes Obj and -y (shapes.inc's Align_Object).
#version 3.7;
#macro Al(Obj, V, P) #debug concat(vstr(3, V, ",", 0, 0), " ", vstr(3, P, ",", 0, 0), "\n") #end
#declare S = sphere { 0, 1 }
Al(S -y, <1, 2, 3>)
Al(S +x - 2*z, 0)
#macro Obj() sphere { 0, 2 } #end
Al(Obj() -y, x)
