// Colour syntax: component keywords after or instead of a colour, float promotion.
#declare A = rgb <1, 0, 0> transmit 0.3;
#declare B = color red 1 green 0.5;
#declare C = color 0.5;
#declare D = rgbt <0.1, 0.2, 0.3, 0.4> filter 0.6;
#declare E = colour blue 0.25;
#debug concat(vstr(5, A, ",", 0, 2), "\n")
#debug concat(vstr(5, B, ",", 0, 2), "\n")
#debug concat(vstr(5, C, ",", 0, 2), "\n")
#debug concat(vstr(5, D, ",", 0, 2), "\n")
#debug concat(vstr(5, E, ",", 0, 2), "\n")
