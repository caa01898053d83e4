// oracle: povray
// inside(): 1 inside the solid (CSG, inverse, clipped_by), 0 outside.
#version 3.7;
#macro I(Name, O, P)
  #debug concat(Name, " ", str(inside(O, P), 0, 0), "\n")
#end
#declare D = difference { box { -1, 1 } sphere { <0,0,-1>, 0.5 } }
I("difference corner", D, <0.9,0.9,0.9>)
I("difference hole", D, <0,0,-0.9>)
I("difference outside", D, <2,0,0>)
#declare Pl = plane { y, 1 }
I("plane surface", Pl, <0,1,0>)
I("plane below", Pl, <0,0.5,0>)
I("plane above", Pl, <0,1.5,0>)
#declare Inv = sphere { 0, 1 inverse }
I("inverse centre", Inv, <0,0,0>)
I("inverse far", Inv, <3,0,0>)
#declare Cl = sphere { 0, 1 clipped_by { plane { z, 0 } } }
I("clipped kept", Cl, <0,0,-0.5>)
I("clipped away", Cl, <0,0,0.5>)
#declare M = merge { sphere { 0, 1 } cylinder { -2*x, 2*x, 0.2 } }
I("merge rod", M, <1.5,0,0>)
I("merge off", M, <1.5,0.5,0>)
#declare Tor = torus { 1, 0.25 scale <1,2,1> }
I("torus tube", Tor, <1,0.4,0>)
I("torus hole", Tor, <0,0,0>)
