#version 3.7;
#declare R = rand(0);
