// Flat and smooth triangles; the smooth ones use interpolated normals for shading.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
light_source { <-3, 6, -8> color rgb 1 }
plane { y, 0 pigment { color rgb 0.6 } }
triangle { <-2.5, 0, 0>, <-0.5, 0, 0.5>, <-1.5, 2, 0> pigment { color rgb <1, 0.5, 0.2> } }
smooth_triangle { <0.5, 0, 0>, <-1, 0, -1>, <2.5, 0, 0.5>, <1, 0, -1>, <1.5, 2, 0>, <0, 1, -1>
  pigment { color rgb <0.3, 0.6, 1> } finish { phong 0.8 phong_size 30 } }
