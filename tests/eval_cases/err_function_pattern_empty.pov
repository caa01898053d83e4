// A pattern function needs a pattern; a colour map is not allowed there.
#version 3.7;
#declare F = function { pattern { color_map { [0 rgb 0] [1 rgb 1] } } }
