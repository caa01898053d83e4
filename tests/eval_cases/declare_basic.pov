// oracle: povray
#version 3.7;
#declare A = 1;
#declare B = A + 2;
#declare V = <1,2,3>;
#declare S = "txt";
#debug concat(str(A,0,6), " ", str(B,0,6), " ", vstr(3,V,",",0,6), " ", S, "\n")
