// A mesh2 octahedron with vertex normals, per-face textures from a texture_list.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
light_source { <-5, 10, -8> color rgb 1 }
plane { y, 0 pigment { color rgb 0.7 } }
mesh2 {
  vertex_vectors { 6, <1,0,0>, <-1,0,0>, <0,1,0>, <0,-1,0>, <0,0,1>, <0,0,-1> }
  normal_vectors { 6, <1,0,0>, <-1,0,0>, <0,1,0>, <0,-1,0>, <0,0,1>, <0,0,-1> }
  texture_list { 2, texture { pigment { color rgb <1, 0.5, 0.1> } finish { phong 0.5 } }
                    texture { pigment { color rgb <0.1, 0.5, 1> } finish { phong 0.5 } } }
  face_indices { 8, <0,2,4>, 0, <2,1,4>, 1, <1,3,4>, 0, <3,0,4>, 1,
                    <0,2,5>, 1, <2,1,5>, 0, <1,3,5>, 1, <3,0,5>, 0 }
  translate y*1.1
}
