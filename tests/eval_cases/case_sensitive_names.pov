// oracle: povray
#version 3.7;
#declare abc = 1;
#declare ABC = 2;
#debug concat(str(abc,0,0), " ", str(ABC,0,0), "\n")
