#version 3.7;
#declare S = "a" + 1;
