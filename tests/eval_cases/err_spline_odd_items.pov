#version 3.7;
#declare S = spline { 0, <1,1,1> 1 }
