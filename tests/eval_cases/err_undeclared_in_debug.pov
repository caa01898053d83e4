#version 3.7;
#declare Value = 1;
#debug str(Valeu, 0, 0)
