// oracle: povray
// trace(): nearest hit, its normal in the optional fourth argument, <0,0,0> on a miss.
#version 3.7;
#declare N = <9, 9, 9>;
#macro T(Name, O, From, Dir)
  #local P = trace(O, From, Dir, N);
  #debug concat(Name, "\n  ", vstr(3, P, ", ", 0, 9), "\n  ", vstr(3, N, ", ", 0, 9), "\n")
#end
#declare Ell = sphere { <0,0,0>, 1 scale <1,2,1> }
T("ellipsoid", Ell, <0,0,-5>, <0,0.1,1>)
T("miss", Ell, <0,5,-5>, <0,0,1>)
#declare D = difference { box { -1, 1 } sphere { <0,0,-1>, 0.5 } }
T("difference", D, <0.1,0,-5>, z)
T("from_inside", D, <0.1,0,0>, z)
#declare P = trace(D, <0.1,0,-5>, z);
#debug concat("no normal\n  ", vstr(3, P, ", ", 0, 9), "\n")
#declare Pl = plane { y, 1 }
T("plane", Pl, <0,5,0>, <1,-1,0>)
#declare U = union { sphere { 0, 1 } sphere { x, 1 inverse } }
T("union", U, <0,0,-5>, <0,0,1>)
T("union_inverse", U, <3,0,0>, <-1,0,0>)
#declare Tri = triangle { <0,0,0>, <1,0,0>, <0,1,0> }
T("triangle_front", Tri, <0.2,0.2,-1>, <0,0,1>)
T("triangle_back", Tri, <0.2,0.2,1>, <0,0,-1>)
#declare ST = smooth_triangle { <0,0,0>, <0,0,-1>, <1,0,0>, <1,0,-1>, <0,1,0>, <0,1,-1> }
T("smooth", ST, <0.2,0.2,-1>, <0,0,1>)
#declare C = cone { <0,0,0>, 1, <0,2,0>, 0.5 scale 2 }
T("cone", C, <0,1,-5>, <0,0,1>)
T("zero_dir", C, <0,1,-5>, <0,0,0>)
#declare Bx = box { <-1,-1,-1>, <1,1,1> rotate <20,30,40> }
T("box_rot", Bx, <0.3,0.2,-5>, <0.05,0.02,1>)
#declare Cl = sphere { 0, 1 clipped_by { plane { z, 0 } } }
T("clipped", Cl, <0,0,-5>, z)
#declare Tor = torus { 1, 0.25 rotate 90*x }
T("torus", Tor, <1,0,-5>, z)
#declare Me = mesh { triangle { <0,0,0>, <1,0,0>, <0,1,0> } rotate 30*x }
T("mesh", Me, <0.2,0.2,-1>, <0,0,1>)
#declare Bnd = sphere { 0, 1 bounded_by { box { <-1,-1,-1>, <1,1,0> } } }
T("bounded", Bnd, <0,0,5>, -z)
