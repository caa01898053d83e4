#version 3.7;
#declare N = dimensions(1);
