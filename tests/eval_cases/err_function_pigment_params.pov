// POV-Ray: "Function parameters for pigment functions are not allowed."
#version 3.7;
#declare F = function(a) { pigment { rgb 1 } }
