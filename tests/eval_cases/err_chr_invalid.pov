#version 3.7;
#declare S = chr(-1);
