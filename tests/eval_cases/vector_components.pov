// oracle: povray
#version 3.7;
#declare P = <1,2,3,4,5>;
#debug concat(str(P.x,0,0), " ", str(P.y,0,0), " ", str(P.z,0,0), " ", str(P.t,0,0), "\n")
#declare Q = <7,8>;
#debug concat(str(Q.u,0,0), " ", str(Q.v,0,0), "\n")
