#version 3.7;
#declare S = str("a", 0, 0);
