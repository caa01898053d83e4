#version 3.7;
#declare L = vlength(<1,2,3,4>);
