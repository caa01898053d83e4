// Refraction through a glass sphere and a glass slab, with total internal reflection at grazing angles.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
global_settings { max_trace_level 10 }
light_source { <-5, 10, -8> color rgb 1 }
plane { y, 0 pigment { checker color rgb 1 color rgb <0.1, 0.3, 0.6> scale 0.5 } }
plane { z, 3 pigment { checker color rgb 1 color rgb <0.6, 0.2, 0.1> scale 0.5 } }
sphere { <-1.2, 1, 0>, 0.9 pigment { color rgbf <1, 1, 1, 1> } interior { ior 1.5 } }
box { <0.4, 0.1, -0.4>, <2.4, 1.9, 0.2> rotate y*-35 pigment { color rgbf <0.9, 1, 0.9, 0.95> } interior { ior 1.33 } }
