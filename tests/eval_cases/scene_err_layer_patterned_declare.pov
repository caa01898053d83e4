// In a layered texture declaration, a patterned texture cannot go on top either.
#version 3.7;
#declare T = texture { pigment { rgb 1 } }
  texture { checker texture { pigment { rgb 0 } } texture { pigment { rgb 1 } } }
