#version 3.7;
#macro Half(A) (A / Missing) #end
#declare X = Half(4) + 1;
