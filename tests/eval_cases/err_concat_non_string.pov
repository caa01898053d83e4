#version 3.7;
#declare S = concat("a", 1);
