// oracle: povray
// function { pattern { ... } }: each pattern's value at a few points (its
// default wave form and frequency, discrete patterns without the modulo).
#version 3.7;
#declare P = array[12] {
  function { pattern { bozo } },
  function { pattern { granite } },
  function { pattern { agate } },
  function { pattern { wood } },
  function { pattern { marble turbulence 0.5 } },
  function { pattern { crackle } },
  function { pattern { checker } },
  function { pattern { hexagon } },
  function { pattern { brick } },
  function { pattern { leopard } },
  function { pattern { wrinkles } },
  function { pattern { spiral1 3 } }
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
