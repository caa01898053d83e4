#version 3.7;
#declare A = sin("x");
