// oracle: povray
// A macro whose body is `#if (C) merge { #else union { #end ... }` gives an object value (as
// shapes.inc's Bevelled_Text does when passed to Center_Object).
#version 3.7;
#macro M(U)
  #if (U) merge { #else union { #end
    sphere { 0, 1 } sphere { x, 1 } }
#end
#macro Width(O) (max_extent(O).x - min_extent(O).x) #end
#debug concat(str(Width(M(0)), 0, 3), " ", str(Width(M(1)), 0, 3), "\n")
#declare O = M(1)
#debug concat(str(max_extent(O).x, 0, 3), "\n")
