// Layered textures: a transparent top layer over an opaque one; last written is on top.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
light_source { <-5, 10, -8> color rgb 1 }
plane { y, 0 pigment { color rgb 0.7 } }
sphere { <-1.2, 1, 0>, 1
  texture { pigment { color rgb <1, 0, 0> } }
  texture { pigment { checker color rgbt <0, 0, 1, 0.5> color rgbt 1 scale 0.4 } } }
box { <0.4, 0, -0.8>, <2.2, 1.8, 0.8>
  texture { pigment { color rgb <0.9, 0.8, 0.2> } finish { phong 1 } }
  texture { pigment { checker color rgbf <0.2, 1, 0.2, 0.7> color rgbt 1 scale 0.5 } finish { ambient 0 diffuse 0.3 } } }
