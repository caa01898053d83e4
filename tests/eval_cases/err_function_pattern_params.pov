// A pattern function always takes x, y, z (POV-Ray: "Function parameters for
// pattern functions are not allowed").
#version 3.7;
#declare F = function(a, b) { pattern { bozo } }
