// Reflection: plain, min/max with falloff, fresnel with an ior, exponent, and metallic.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
light_source { <-5, 10, -8> color rgb 1 }
plane { y, 0 pigment { checker color rgb 1 color rgb <0.2, 0.3, 0.6> } }
background { color rgb <0.6, 0.7, 0.9> }
sphere { <-2.4, 0.6, 0>, 0.55 pigment { color rgb 0.1 } finish { reflection 0.7 } }
sphere { <-1.2, 0.6, 0>, 0.55 pigment { color rgb 0.1 } finish { reflection { 0.1, 0.9 falloff 2 } } }
sphere { <0, 0.6, 0>, 0.55 pigment { color rgb 0.1 } finish { reflection { 0, 1 fresnel } } interior { ior 1.8 } }
sphere { <1.2, 0.6, 0>, 0.55 pigment { color rgb 0.1 } finish { reflection { 0.6 exponent 2 } } }
sphere { <2.4, 0.6, 0>, 0.55 pigment { color rgb <1, 0.6, 0.2> } finish { reflection { 0.8 metallic } } }
