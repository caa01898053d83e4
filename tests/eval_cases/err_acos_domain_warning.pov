#version 3.7;
#declare A = acos(2);
#debug str(A, 0, 1)
#debug "\n"
