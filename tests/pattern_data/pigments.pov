// Reference renders of pattern values where POV-Ray's render-time state matters (the wave sources
// of ripples and waves follow global number_of_waves only at render time). One case per render
// (Declare=CASE=n); a linear 16-bit pixel holds the pattern value through a black-to-white map.
// Rendered by tools/pattern_reference.sh at 24x24 pixels without anti-aliasing.
#version 3.7;
#ifndef (CASE) #declare CASE = 0; #end
global_settings {
  assumed_gamma 1
  #switch (CASE)
    #case (0) number_of_waves 5 #break
    #case (1) number_of_waves 3 #break
  #end
}
camera { orthographic location <0, 0, -10> direction z right x * 6 up y * 6 }
plane { -z, 0
  texture {
    pigment {
      #switch (CASE)
        #case (0) ripples #break
        #case (1) waves frequency 2 #break
      #end
      color_map { [0 rgb 0] [1 rgb 1] }
    }
    finish { ambient 1 diffuse 0 }
  }
}
