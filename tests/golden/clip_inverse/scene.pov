// clipped_by leaves holes open; inverse turns an object inside out inside a difference.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
light_source { <-5, 10, -8> color rgb 1 }
plane { y, 0 pigment { color rgb 0.7 } }
sphere { 0, 1 clipped_by { plane { y, 0.3 } } pigment { color rgb <1, 0.5, 0.2> } finish { diffuse 0.7 }
  rotate x*-30 translate <-1.4, 1, 0> }
intersection { box { -0.8, 0.8 } sphere { 0, 0.95 inverse }
  pigment { color rgb <0.3, 0.7, 1> } rotate y*30 translate <1.4, 1, 0> }
