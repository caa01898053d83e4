// oracle: povray
#version 3.7;
#declare Simple = 0;
#declare F =
#if (Simple)
  function(a) { a * 2 }
#else
  function(a) { a * 3 }
#end
#debug concat(str(F(2),0,0), "\n")
