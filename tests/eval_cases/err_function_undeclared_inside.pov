#version 3.7;
#declare F = function(a) { a + Nope }
