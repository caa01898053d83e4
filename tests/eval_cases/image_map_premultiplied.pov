// oracle: povray
// `premultiplied on` declares an RGBA file's colours premultiplied: image_map lookups divide
// them by alpha (with and without interpolation); the default (off) keeps them.
#version 3.7;
global_settings { assumed_gamma 1 }
#declare F = "../images/rgba8.png"
#declare S = function { pigment { image_map { png F gamma 1 } } }
#declare P = function { pigment { image_map { png F gamma 1 premultiplied on } } }
#declare Q = function { pigment { image_map { png F premultiplied 1 interpolate 2 } } }
#declare I = 0;
#while (I < 4)
  #declare U = (I + 3.5) / 8;
  #debug concat(vstr(5, S(U, 0.3, 0), " ", 0, 5), "\n")
  #debug concat(vstr(5, P(U, 0.3, 0), " ", 0, 5), "\n")
  #debug concat(vstr(5, Q(U + 0.03, 0.62, 0), " ", 0, 5), "\n")
  #declare I = I + 1;
#end
