#version 3.7;
#declare C = srgb 0.5;
