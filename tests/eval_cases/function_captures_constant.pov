// oracle: povray
#version 3.7;
#declare K = 10;
#declare F = function(a) { a + K }
#declare K = 20;
#debug concat(str(F(1),0,0), "\n")
