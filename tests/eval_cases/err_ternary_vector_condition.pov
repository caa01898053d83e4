#version 3.7;
#declare A = (<1,2,3> ? 1 : 2);
