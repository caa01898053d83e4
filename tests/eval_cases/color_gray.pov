// oracle: povray
#version 3.7;
#declare C = rgb <.1,.2,.3>;
#declare W = rgb 1;
#debug concat(str(C.gray,0,4), " ", str(W.gray,0,4), "\n")
