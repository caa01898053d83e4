// An orthographic camera sized by look_at distance (reference section 1.5).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
light_source { <-5, 10, -8> color rgb 1 }
plane { y, 0 pigment { checker color rgb 1 color rgb 0.4 } }
sphere { <0, 1, 0>, 1 pigment { color rgb <1, 0.5, 0.1> } }
cylinder { <-2, 0, 1>, <-2, 2, 1>, 0.4 pigment { color rgb <0.3, 0.6, 1> } }
camera { orthographic location <2, 5, -6> look_at <0, 0.5, 0> }
