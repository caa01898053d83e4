// Rectangular area lights of different sizes (default adaptive: full, non-uniform weights):
// a 5x3 grid with unequal axes and a 1x7 line light, casting soft shadows of a box and a sphere.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.6, 0> angle 50 right x*4/3 }
light_source { <-2, 5, -2> color rgb <0.7, 0.7, 0.6> area_light <2, 0, 0>, <0, 0, 1>, 5, 3 }
light_source { <3, 4, 1> color rgb <0.3, 0.35, 0.5> area_light <0, 0, 3>, <1, 0, 0>, 7, 1 }
plane { y, 0 pigment { color rgb 1 } }
box { <-1.5, 0, -0.5>, <-0.5, 1.2, 0.5> pigment { color rgb <1, 0.4, 0.3> } }
sphere { <1, 0.7, 0>, 0.7 pigment { color rgb <0.4, 0.8, 0.4> } finish { phong 0.5 } }
