// There is no image_map shortcut in a texture: POV-Ray allows it only in a pigment.
#version 3.7;
sphere { 0, 1 texture { image_map { png "../images/rgb8.png" } } }
