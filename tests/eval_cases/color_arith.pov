// oracle: povray
#version 3.7;
#declare A = rgb <1,0,0>;
#declare B = rgbt <0,1,0,0.5>;
#debug concat(vstr(5,A + B,",",0,2), " ", vstr(5,A * 0.5,",",0,2), " ", vstr(5,(A + B) / 2,",",0,3), "\n")
