// circular area lights: a fixed disc and an oriented one (orient turns its disc toward every point),
// above spheres whose shadows show the round penumbrae.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.5, 0> angle 55 right x*4/3 }
light_source { <-3, 4, 0> color rgb <0.8, 0.6, 0.5> area_light <2, 0, 0>, <0, 0, 2>, 6, 6 circular }
light_source { <3, 2.5, 1> color rgb <0.4, 0.5, 0.8> area_light <1.5, 0, 0>, <0, 1.5, 0>, 5, 5 circular orient }
plane { y, 0 pigment { color rgb 1 } }
sphere { <-1.2, 0.6, 0>, 0.6 pigment { color rgb 1 } }
sphere { <1.2, 0.5, 0.3>, 0.5 pigment { color rgb <1, 0.9, 0.5> } }
box { <-0.2, 0, 1>, <0.2, 2, 1.4> pigment { color rgb 0.8 } }
