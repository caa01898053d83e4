#version 3.7;
#declare A = Bogus + 1;
