// A patterned texture cannot be layered over another texture (POV-Ray's Link_Textures).
#version 3.7;
#declare Plain = texture { pigment { rgb 1 } }
sphere { 0, 1
  texture { Plain }
  texture { checker texture { pigment { rgb 0 } } texture { pigment { rgb 1 } } }
}
