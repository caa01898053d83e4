// A 9x9 area light with adaptive 0: corners first, subdivided where they differ by more than 0.1
// (and always for the first 0 levels); the penumbra of a thin post and a slab.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -5> look_at <0, 0, 0.5> angle 55 right x*4/3 }
light_source { <0, 4, 1> color rgb 1 area_light <3, 0, 0>, <0, 0, 3>, 9, 9 adaptive 0 }
plane { y, 0 pigment { color rgb 0.9 } }
cylinder { <-1, 0, 0>, <-1, 1.5, 0>, 0.15 pigment { color rgb <0.9, 0.5, 0.2> } }
box { <0.3, 0.8, -0.6>, <1.8, 0.9, 0.6> pigment { color rgb <0.3, 0.5, 0.9> } }
