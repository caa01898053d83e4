// oracle: povray
#version 3.7;
#declare A = rgb 0.5;
#declare B = rgb <1,0,0>;
#declare C = rgbf <1,2,3,4>;
#declare D = rgbt <1,2,3,4>;
#declare E = rgbft <1,2,3,4,5>;
#declare F = rgbf 0.5;
#declare G = rgbt 0.5;
#debug concat(vstr(5,A,",",0,2), "\n")
#debug concat(vstr(5,B,",",0,2), "\n")
#debug concat(vstr(5,C,",",0,2), "\n")
#debug concat(vstr(5,D,",",0,2), "\n")
#debug concat(vstr(5,E,",",0,2), "\n")
#debug concat(vstr(5,F,",",0,2), "\n")
#debug concat(vstr(5,G,",",0,2), "\n")
