// An empty argument between commas is reported at its place (POV-Ray 3.7 rejects it too).
#version 3.7;
#macro M(A, B, C) #end
M(1, , 3)
