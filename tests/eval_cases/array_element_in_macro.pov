// oracle: povray
#version 3.7;
#declare A = array[2] {3, 4};
#macro Sum(Arr) (Arr[0] + Arr[1]) #end
#debug concat(str(Sum(A),0,0), "\n")
