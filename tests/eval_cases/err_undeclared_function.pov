#version 3.7;
#declare A = foo(1);
