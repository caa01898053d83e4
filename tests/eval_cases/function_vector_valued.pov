// oracle: povray
// Vector-valued functions called from the scene language: transform and pigment functions.
#version 3.7;
#declare T = transform { rotate <10, 20, 30> scale <1, 2, 3> translate <0.5, -1, 2> }
#declare F = function { transform { T } }
#declare V = F(1, 2, 3);
#debug concat(vstr(3, V, ", ", 0, 9), "\n")
#declare G = function { transform { T inverse } }
#declare W = G(V.x, V.y, V.z);
#debug concat(vstr(3, W, ", ", 0, 9), "\n")
#declare P = function { pigment { gradient x color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } } }
#declare C = P(0.25, 0, 0);
#debug concat(vstr(3, C, ", ", 0, 9), "\n")
#debug concat(str(P(0.75, 0, 0).red, 0, 9), " ", str(P(0.75, 0, 0).blue, 0, 9), " ", str(P(0.5, 7, 7).gray, 0, 9), "\n")
#declare Q = function { pigment { checker color rgbf <1, 1, 1, 0.5> color rgbt <0, 0, 0, 0.25> scale 2 } }
#declare D = Q(0.5, 0.5, 0.5);
#debug concat(vstr(5, D, ", ", 0, 9), "\n")
#declare D = Q(2.5, 0.5, 0.5);
#debug concat(vstr(5, D, ", ", 0, 9), "\n")
