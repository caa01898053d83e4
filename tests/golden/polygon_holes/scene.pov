// A polygon with a square hole (two sub-polygons) and a star-shaped polygon.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
light_source { <-5, 10, -8> color rgb 1 }
plane { y, 0 pigment { color rgb 0.6 } }
polygon { 10, <-1,-1>, <1,-1>, <1,1>, <-1,1>, <-1,-1>, <-0.4,-0.4>, <0.4,-0.4>, <0.4,0.4>, <-0.4,0.4>, <-0.4,-0.4>
  pigment { color rgb <0.9, 0.3, 0.2> } translate <-1.3, 1.2, 0> }
polygon { 6, <0,1>, <0.3,-0.8>, <-0.6,0.4>, <0.6,0.4>, <-0.3,-0.8>, <0,1>
  pigment { color rgb <0.2, 0.5, 0.9> } rotate y*20 translate <1.4, 1.2, 0> }
