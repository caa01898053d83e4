#version 3.7;
#declare C = rgb 1;
#declare L = vlength(C);
