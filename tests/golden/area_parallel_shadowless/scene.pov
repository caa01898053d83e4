// A parallel area light (every sample aimed from point_at), an area cylinder light, and a
// shadowless area light that only adds diffuse light.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.6, 0> angle 55 right x*4/3 }
light_source { <-6, 8, -2> color rgb <0.8, 0.7, 0.5> parallel point_at <0, 0, 0> area_light <1, 0, 0>, <0, 0, 1>, 4, 4 }
light_source { <4, 3, 0> color rgb <0.3, 0.4, 0.8> cylinder point_at <0, 0, 0> radius 2 falloff 3 area_light <0, 0, 0.6>, <0, 0.6, 0>, 3, 3 }
light_source { <0, 3, -4> color rgb 0.2 shadowless area_light <1, 0, 0>, <0, 1, 0>, 3, 3 }
plane { y, 0 pigment { color rgb 1 } }
sphere { <-0.8, 0.6, 0>, 0.6 pigment { color rgb <1, 0.8, 0.6> } }
box { <0.6, 0, -0.4>, <1.4, 1.2, 0.4> pigment { color rgb 0.9 } }
