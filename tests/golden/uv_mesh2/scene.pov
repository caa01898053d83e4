// uv_mapping on meshes: a mesh2 with uv_vectors and uv_indices (a quad showing the image twice
// across), a mesh of triangles with uv_vectors, a uv-mapped bump_map, and a mesh without uv
// vectors (uv <0, 0> everywhere).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0.5, -5> look_at <0, 0.2, 0> angle 50 right x*4/3 }
light_source { <-3, 5, -8> rgb 1 }
#declare Img = "../../images/rgb8.png";
mesh2 {
  vertex_vectors { 4, <-1, -1, 0>, <1, -1, 0>, <1, 1, 0>, <-1, 1, 0> }
  uv_vectors { 4, <0, 0>, <2, 0>, <2, 1>, <0, 1> }
  face_indices { 2, <0, 1, 2>, <0, 2, 3> }
  uv_indices { 2, <0, 1, 2>, <0, 2, 3> }
  uv_mapping
  texture { pigment { image_map { png Img interpolate 2 } } finish { ambient 0.4 diffuse 0.6 } }
  rotate y*25 translate <-1.2, 0.3, 0.5>
}
mesh {
  triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> uv_vectors <0, 0>, <1, 0>, <0, 1> }
  triangle { <1, 0, 0>, <1, 1, 0>, <0, 1, 0> uv_vectors <1, 0>, <1, 1>, <0, 1> }
  texture { uv_mapping
    pigment { image_map { png Img } }
    normal { bump_map { png "../../images/grey8.png" bump_size 2 } }
    finish { ambient 0.3 diffuse 0.7 } }
  scale 1.4 rotate y*-20 translate <0.5, -0.6, 0>
}
mesh {
  triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> }
  uv_mapping
  pigment { image_map { png Img } translate <-0.3, -0.1, 0> }
  finish { ambient 1 diffuse 0 }
  scale 0.6 translate <1.3, 1, 0>
}
