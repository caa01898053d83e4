// oracle: povray
#version 3.7;
#macro Sq(A) (A*A) #end
#debug concat(str(Sq(3)+1,0,0), "\n")
#macro Twice(A) #local R = A*2; R #end
#debug concat(str(Twice(21),0,0), "\n")
