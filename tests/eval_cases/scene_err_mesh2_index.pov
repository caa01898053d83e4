// A mesh2 face that refers to a vertex that does not exist.
mesh2 {
  vertex_vectors { 3, <0, 0, 0>, <1, 0, 0>, <0, 1, 0> }
  face_indices { 2, <0, 1, 2>, <0, 2, 3> }
}
