// oracle: povray
#version 3.7;
#declare A = 3;
#debug concat(str(-A,0,0), " ", str(+A,0,0), " ", str(--A,0,0), " ", str(!A,0,0), " ", str(!0,0,0), " ", str(-x.x,0,0), "\n")
