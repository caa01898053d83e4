// The default right vector <1.33,0,0> with a hand-set direction and up, and a mirrored right.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
light_source { <-5, 10, -8> color rgb 1 }
plane { y, -1 pigment { checker color rgb 1 color rgb 0.3 } }
sphere { <0, 0, 5>, 1 pigment { color rgb <1, 0.3, 0.3> } }
sphere { <1.6, 0.5, 6>, 0.6 pigment { color rgb <0.3, 1, 0.3> } }
camera { location <0, 0, 0> direction <0, 0, 1.5> up <0, 1, 0> right <-1.33, 0, 0> }
