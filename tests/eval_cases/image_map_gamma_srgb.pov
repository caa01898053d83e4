// oracle: povray
// `gamma srgb` in an image_map (read as the sRGB transfer curve, not as a colour), then
// interpolate; compared with an explicit power-law gamma, read back through pigment functions.
#version 3.7;
global_settings { assumed_gamma 1 }
#declare S = function { pigment { image_map { png "../images/rgb8.png" gamma srgb interpolate 2 } } }
#declare G = function { pigment { image_map { png "../images/rgb8.png" gamma 2.2 } } }
#declare L = function { pigment { image_map { png "../images/rgb8.png" gamma srgb } } }
#debug concat(vstr(3, S(0.3, 0.4, 0), " ", 0, 6), "\n")
#debug concat(vstr(3, G(0.3, 0.4, 0), " ", 0, 6), "\n")
#debug concat(vstr(3, L(0.7, 0.1, 0), " ", 0, 6), "\n")
