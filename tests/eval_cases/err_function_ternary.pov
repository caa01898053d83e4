#version 3.7;
#declare F = function(a) { a > 1 ? 2 : 3 }
