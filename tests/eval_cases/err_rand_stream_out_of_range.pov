#version 3.7;
#declare S = seed(1);
#declare R = rand(S + 1);
