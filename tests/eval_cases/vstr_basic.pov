// oracle: povray
#version 3.7;
#declare C = rgbft <0.1,0.2,0.3,0.4,0.5>;
#debug concat(vstr(3, <1,2,3>, ", ", 0, 1), " ", vstr(2, <1.5,2.5>, "/", 0, 0), " ", vstr(5, C, " ", 0, 2), " ", vstr(4, <1,2,3>, ",", 0, 0), "\n")
