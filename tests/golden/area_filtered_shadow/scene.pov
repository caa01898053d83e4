// Soft coloured shadows: an area light through filtering and transmitting objects, and the floor's
// penumbra seen in a mirror (area lights in reflected and refracted rays).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.8, 0> angle 55 right x*4/3 }
light_source { <0, 6, -2> color rgb 1 area_light <2, 0, 0>, <0, 0, 2>, 5, 5 }
plane { y, 0 pigment { color rgb 1 } }
box { <-2.4, 1, -0.6>, <-1.2, 1.1, 0.6> pigment { color rgbf <1, 0.3, 0.1, 0.7> } }
sphere { <0, 1, 0>, 0.55 pigment { color rgbf <0.2, 0.5, 1, 0.8> } interior { ior 1.3 } }
box { <1.2, 0.9, -0.6>, <2.4, 1.0, 0.6> pigment { color rgbt <0.3, 1, 0.3, 0.6> } }
box { <-3, 0, 2>, <3, 2.5, 2.1> pigment { color rgb 0.2 } finish { reflection 0.6 } }
