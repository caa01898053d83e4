// assumed_gamma 2.2: the scene's numbers are taken as gamma-encoded; the output stage decodes them first.
#version 3.7;
global_settings { assumed_gamma 2.2 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
light_source { <-5, 10, -8> color rgb 1 }
background { color rgb <0.5, 0.2, 0.01> }
plane { y, 0 pigment { checker color rgb 0.8 color rgb 0.3 } }
sphere { <0, 1, 0>, 1 pigment { color rgb <0.9, 0.5, 0.2> } finish { specular 0.6 } }
sphere { <2, 0.5, -1>, 0.5 pigment { srgb <0.2, 0.6, 0.9> } }
