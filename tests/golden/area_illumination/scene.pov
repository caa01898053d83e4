// area_illumination: a large, close light shades every sample with its own direction and distance
// (diffuse, phong and specular), next to the same light without it; fade per sample.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -5> look_at <0, 0.6, 0> angle 55 right x*4/3 }
light_source { <-1.5, 1.8, -0.8> color rgb <1, 0.8, 0.6> area_light <2.5, 0, 0>, <0, 1.5, 1.5>, 5, 5 area_illumination
  fade_distance 1.5 fade_power 1 }
light_source { <1.8, 1.8, -0.8> color rgb <0.6, 0.8, 1> area_light <2.5, 0, 0>, <0, 1.5, 1.5>, 5, 5 }
plane { y, 0 pigment { color rgb 0.8 } }
sphere { <-1.3, 0.6, 0.3>, 0.6 pigment { color rgb 1 } finish { phong 0.8 phong_size 40 } }
sphere { <1.3, 0.6, 0.3>, 0.6 pigment { color rgb 1 } finish { specular 0.8 roughness 0.01 } }
box { <-0.15, 0, 0.8>, <0.15, 1.6, 1.1> pigment { color rgb <0.9, 0.7, 0.4> } }
