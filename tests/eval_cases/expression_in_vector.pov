// oracle: povray
#version 3.7;
#declare A = 2;
#debug concat(vstr(3,<A, A*2, A*A>,",",0,0), " ", vstr(3,<-A, 1+1, (A > 1)>,",",0,0), "\n")
