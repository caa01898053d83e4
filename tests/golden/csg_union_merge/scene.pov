// Transparent union (inner surfaces visible) next to a transparent merge (inner surfaces removed).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
light_source { <-5, 10, -8> color rgb 1 }
plane { y, 0 pigment { checker color rgb 1 color rgb 0.3 } }
#declare Blob = union { sphere { <-0.4, 0, 0>, 0.7 } sphere { <0.4, 0, 0>, 0.7 } };
union { sphere { <-0.4, 0, 0>, 0.7 } sphere { <0.4, 0, 0>, 0.7 }
  pigment { color rgbt <0.3, 0.6, 1, 0.6> } translate <-1.3, 1, 0> }
merge { sphere { <-0.4, 0, 0>, 0.7 } sphere { <0.4, 0, 0>, 0.7 }
  pigment { color rgbt <0.3, 0.6, 1, 0.6> } translate <1.3, 1, 0> }
