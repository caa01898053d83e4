// oracle: povray
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare C = srgb <0.5, 0.2, 1>;
#debug concat(vstr(3,C,",",0,4), "\n")
