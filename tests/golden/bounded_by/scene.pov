// bounded_by on a union clips it (POV-Ray keeps manual bounds on CSG).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
light_source { <-5, 10, -8> color rgb 1 }
plane { y, 0 pigment { color rgb 0.7 } }
sphere { <-1.4, 1, 0>, 1 pigment { color rgb <1, 0.4, 0.3> } }
union { sphere { <1.4, 1, 0>, 1 } sphere { <1.4, 1.9, 0>, 0.4 }
  bounded_by { box { <0.4, 0, -1>, <1.6, 2.5, 1> } } pigment { color rgb <0.3, 0.5, 1> } }
