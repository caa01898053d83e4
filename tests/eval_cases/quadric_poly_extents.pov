// oracle: povray
#version 3.7;
// POV-Ray's boxes: an ellipsoid quadric has its own (moved by transforms), a poly has none.
#declare E = quadric { <4, 1, 0.25>, <0, 0, 0>, <0, 0, 0>, -1 translate <1, 2, 3> }
#declare Q = quartic { <1, 0, 0, 0, 2, 0, 0, 2, 0, -1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 2, 0, 1, 0, 0, 0, 0, 1, 0, -1, 0, 0> }
#debug concat(vstr(3, min_extent(E), ",", 0, 6), "\n")
#debug concat(vstr(3, max_extent(E), ",", 0, 6), "\n")
#debug concat(vstr(3, min_extent(Q), ",", 0, 1), "\n")
#debug concat(str(inside(E, <1, 2, 3>), 0, 0), " ", str(inside(E, <2, 2, 3>), 0, 0), "\n")
#debug concat(str(inside(Q, <0, 0, 0>), 0, 0), "\n")
