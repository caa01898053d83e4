// oracle: povray
// Pattern functions with value modifiers, turbulence, warps and transforms.
#version 3.7;
#declare P = array[12] {
  function { pattern { gradient x frequency 3 phase 0.2 } },
  function { pattern { gradient <1, 2, 0> sine_wave } },
  function { pattern { onion scallop_wave scale 0.5 } },
  function { pattern { spherical cubic_wave translate <1, 0, 0> } },
  function { pattern { boxed poly_wave 2.5 } },
  function { pattern { bumps scale 0.2 } },
  function { pattern { bozo turbulence 0.6 octaves 3 lambda 2.5 } },
  function { pattern { granite warp { repeat x * 0.7 flip y } } },
  function { pattern { dents rotate 30 * z warp { turbulence 0.3 } } },
  function { pattern { ripples noise_generator 1 } },
  function { pattern { wood warp { black_hole <0.5, 0, 0>, 1.5 } } },
  function { pattern { radial triangle_wave frequency -2 } }
}
#declare Q = array[4] { <0.3, 0.7, -1.2>, <2.5, -0.25, 0.125>, <-3, 4, 5.5>,
  <0.1, -0.2, 0.3> }
#for (I, 0, 11)
  #declare F = P[I];
  #for (J, 0, 3)
    #declare V = Q[J];
    #debug concat(str(I, 0, 0), ": ", str(F(V.x, V.y, V.z), 0, 9), "\n")
  #end
  #undef F
#end
