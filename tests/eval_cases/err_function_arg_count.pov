#version 3.7;
#declare F = function(a, b) { a + b }
#declare A = F(1);
