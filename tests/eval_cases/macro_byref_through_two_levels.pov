// oracle: povray
#version 3.7;
#macro In(Q) #declare Q = Q * 10; #end
#macro Out(P) In(P) #end
#declare N = 2;
Out(N)
#debug concat(str(N,0,0), "\n")
