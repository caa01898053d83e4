// A texture where the radius of a sphere belongs.
#declare T = texture { pigment { rgb 1 } }
sphere { <0, 0, 0>, T }
