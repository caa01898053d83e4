// oracle: povray
// Pigment and transform functions called inside float functions (as function patterns use them).
#version 3.7;
#declare P = function { pigment { gradient x color_map { [0 rgbft <0, 0, 0, 0, 0>] [1 rgbft <1, 0.5, 0.25, 0.4, 0.8>] } } }
#declare T = function { transform { rotate <0, 0, 90> translate <1, 2, 3> } }
#declare F = function { P(x, y, z).red * 2 + P(x, y, z).gray }
#declare G = function(a, b) { P(a * b, 0, 0).green + P(a, 0, 0).blue + P(b, 0, 0).filter }
#declare H = function { P(x, 0, 0).transmit - P(x, 0, 0).t + T(x, y, z).y + T(x, y, z).x }
#declare K = function { F(x * 0.5, y, z) + T(x, y, z).z }
#debug concat(str(F(0.3, 0, 0), 0, 6), " ", str(F(0.9, 5, 5), 0, 6), "\n")
#debug concat(str(G(0.5, 0.6), 0, 6), " ", str(G(0.2, 0.1), 0, 6), "\n")
#debug concat(str(H(0.25, 0.5, 0.75), 0, 6), "\n")
#debug concat(str(K(0.8, 0.1, 0.2), 0, 6), "\n")
