// conserve_energy dims what is seen through a reflective transparent plate.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
light_source { <-5, 10, -8> color rgb 1 }
plane { y, 0 pigment { checker color rgb 1 color rgb <0.8, 0.2, 0.1> } }
background { color rgb <0.2, 0.6, 0.3> }
box { <-2.2, 0.2, -0.5>, <-0.2, 2, -0.45> pigment { color rgbt 1 } finish { reflection 0.5 } }
box { <0.2, 0.2, -0.5>, <2.2, 2, -0.45> pigment { color rgbt 1 } finish { reflection 0.5 conserve_energy } }
