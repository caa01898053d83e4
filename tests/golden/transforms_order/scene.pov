// Transform order: translate-then-rotate vs rotate-then-translate, scale, matrix shear, and a texture moved by a later transform only.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
light_source { <-5, 10, -8> color rgb 1 }
plane { y, 0 pigment { checker color rgb 1 color rgb 0.5 } translate x*0.5 }
box { -0.4, 0.4 translate x*1.5 rotate y*45 translate y*0.4 pigment { color rgb <1, 0.3, 0.2> } }
box { -0.4, 0.4 rotate y*45 translate x*1.5 translate <-3, 0.4, 0> pigment { color rgb <0.2, 0.3, 1> } }
sphere { 0, 0.5 scale <1, 2, 1> translate <0, 1, 1> pigment { checker color rgb 1 color rgb <0.9, 0.6, 0.1> scale 0.25 } }
box { -0.4, 0.4 matrix <1, 0, 0, 0.5, 1, 0, 0, 0, 1, 0, 0, 0> translate <0, 0.4, -1.5> pigment { color rgb <0.3, 0.9, 0.3> } }
