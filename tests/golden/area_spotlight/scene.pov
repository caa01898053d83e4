// An area spotlight: the cone is evaluated at the centre, the shadow over the area; with fade.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.5, 0.5> angle 55 right x*4/3 }
light_source { <0, 5, -1> color rgb <1, 0.9, 0.8> spotlight point_at <0, 0, 0.5> radius 20 falloff 35 tightness 5
  area_light <1.5, 0, 0>, <0, 0, 1.5>, 6, 6 fade_distance 4 fade_power 2 }
light_source { <-4, 3, -3> color rgb 0.15 }
plane { y, 0 pigment { color rgb 1 } }
sphere { <0.3, 0.7, 0.5>, 0.5 pigment { color rgb <0.8, 0.3, 0.3> } finish { specular 0.6 roughness 0.02 } }
cone { <-1.2, 0, 0.8>, 0.4, <-1.2, 1.4, 0.8>, 0 pigment { color rgb <0.3, 0.8, 0.4> } }
