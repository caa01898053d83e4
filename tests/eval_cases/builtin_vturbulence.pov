// oracle: povray
#version 3.7;
#declare V1 = vturbulence(2, 0.5, 6, <0.3, 0, 1.2>);
#declare V2 = vturbulence(2.3, 0.6, 4, <-1.7, 2.5, 0.25>);
#declare V3 = vturbulence(2, 0.5, 1, <10.5, -3.25, 7>);
#debug concat(vstr(3, V1, " ", 0, 6), "\n")
#debug concat(vstr(3, V2, " ", 0, 6), "\n")
#debug concat(vstr(3, V3, " ", 0, 6), "\n")
