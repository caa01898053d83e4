#version 3.7;
// POV-Ray: "Zero or Negative Image Repeat Vector."
box { 0, 1 texture { material_map { png "../images/palette.png" repeat <2, 0> texture { pigment { rgb 1 } } } } }
