// Phong and specular highlights of several sizes, and metallic highlights.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
light_source { <-5, 8, -8> color rgb 1 }
plane { y, 0 pigment { color rgb 0.3 } }
sphere { <-2.1, 1, 0>, 0.65 pigment { color rgb <0.8, 0.2, 0.1> } finish { phong 1 phong_size 10 } }
sphere { <-0.7, 1, 0>, 0.65 pigment { color rgb <0.8, 0.2, 0.1> } finish { phong 0.8 phong_size 120 } }
sphere { <0.7, 1, 0>, 0.65 pigment { color rgb <0.1, 0.3, 0.8> } finish { specular 0.8 roughness 0.02 } }
sphere { <2.1, 1, 0>, 0.65 pigment { color rgb <1, 0.7, 0.2> } finish { specular 0.9 roughness 0.01 metallic } }
