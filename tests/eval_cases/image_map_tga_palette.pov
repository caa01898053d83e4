// oracle: povray
// Colour-mapped TGA files (raw and run-length encoded) keep their palette: palette `filter`
// and `transmit` entries apply, and the colours come from the (gamma-decoded) colour map.
#version 3.7;
global_settings { assumed_gamma 1 }
#declare A = function { pigment { image_map { tga "../images/palette.tga" filter 1, 0.5 } } }
#declare B = function { pigment { image_map { tga "../images/palette_rle.tga" transmit 2, 0.25 } } }
#declare I = 0;
#while (I < 4)
  #declare U = (2 * I + 0.5) / 8;
  #debug concat(vstr(5, A(U, 0.9, 0), " ", 0, 5), "\n")
  #debug concat(vstr(5, B(U, 0.2, 0), " ", 0, 5), "\n")
  #declare I = I + 1;
#end
