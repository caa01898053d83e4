// Boxes (corners in any order), capped and open cylinders, cones.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
light_source { <-5, 10, -8> color rgb 1 }
light_source { <6, 4, -6> color rgb 0.3 }
plane { y, 0 pigment { color rgb 0.8 } }
box { <-1.2, 0, 0.5>, <-2.6, 1.2, -0.5> pigment { color rgb <0.2, 0.5, 1> } rotate y*20 }
cylinder { <0, 0, 0>, <0, 1.5, 0>, 0.5 pigment { color rgb <1, 0.3, 0.3> } }
cylinder { <0.8, 0.3, -1.5>, <0.2, 0.3, -2.5>, 0.3 open pigment { color rgb <0.3, 1, 0.3> } finish { diffuse 0.6 } }
cone { <2, 0, 0>, 0.8, <2, 1.6, 0>, 0.1 pigment { color rgb <1, 1, 0.3> } }
cone { <1.2, 1.8, -1>, 0.4, <2.2, 2.2, -1>, 0 open pigment { color rgb <1, 0.3, 1> } }
