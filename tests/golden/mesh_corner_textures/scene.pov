// Mesh triangles with a texture per corner: each corner's texture is shaded in full (finish,
// highlights, reflection) and the results blended by the hit's barycentric weights. A mesh with
// `texture_list { A, B, C }` triangles (one instance rotated, so the weights are taken in object
// space), a mesh2 with three texture indices per face, a transparent corner that lets shadows
// through in part.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.2, -5> look_at <0, 0.2, 0> right x * 4/3 }
light_source { <-4, 8, -6> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
plane { y, -1 pigment { checker rgb 0.9 rgb 0.6 } }
#declare A = texture { pigment { rgb <1, 0.1, 0.1> } finish { phong 0.9 phong_size 40 } }
#declare B = texture { pigment { checker rgb <0.1, 1, 0.2> rgb 0.1 scale 0.15 } }
#declare C = texture { pigment { rgbt <0.2, 0.3, 1, 0.7> } finish { reflection 0.3 } }
#declare M = mesh {
  triangle { <-1, -1, 0>, <1, -1, 0>, <0, 1, 0> texture_list { A, B, C } }
  triangle { <1, -1, 0>, <1.2, 1, 0.3>, <0, 1, 0> texture_list { B, B, A } }
}
object { M translate <-1.6, 0, 0> }
object { M rotate y * 40 scale 0.8 translate <0.5, 0, 1> }
mesh2 {
  vertex_vectors { 4, <0, -1, 0>, <1.2, -1, -0.5>, <1.4, 0.8, 0>, <0.1, 0.6, -0.6> }
  texture_list { 3, texture { A } texture { B } texture { C } }
  face_indices { 2, <0, 1, 2>, 0, 1, 2, <0, 2, 3>, 2, 0, 1 }
  translate <1.3, 0, -0.5>
}
