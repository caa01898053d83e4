// oracle: povray
// A string with a closing brace inside a mesh2 number list (in a directive) does not end the list.
#version 3.7;
mesh2 {
  vertex_vectors { 3, <0, 0, 0>, <1, 0, 0>, #debug "}\n" <0, 1, 0> }
  face_indices { 1, <0, 1, 2> #if (1) #debug "{ in a face list }\n" #end }
}
#debug "done\n"
