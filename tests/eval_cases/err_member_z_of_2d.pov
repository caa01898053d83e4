#version 3.7;
#declare A = <1,2>;
#declare B = A.z;
