// oracle: povray
#version 3.7;
#debug concat(str(pi,0,10), " ", str(true,0,0), " ", str(yes,0,0), " ", str(on,0,0), " ", str(false,0,0), " ", str(no,0,0), " ", str(off,0,0), "\n")
