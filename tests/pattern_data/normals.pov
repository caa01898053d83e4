// Reference images of POV-Ray's bump normals, one per case (Declare=CASE=n on the command line).
// A white plane facing the camera is lit by three parallel lights, red from -z, green from
// <1,0,-1> and blue from <0,1,-1>, with pure diffuse shading: each channel of a linear 16-bit pixel
// is N·L for its light, so the test can recover the perturbed normal N at every pixel centre.
// Rendered by tools/pattern_reference.sh at 24x24 pixels without anti-aliasing.
#version 3.7;
global_settings { assumed_gamma 1 ambient_light 0 }
camera { orthographic location <0, 0, -10> direction z right x * 6 up y * 6 }
light_source { <0, 0, -1000> color rgb x parallel point_at <0, 0, 0> }
light_source { <1000, 0, -1000> color rgb y parallel point_at <0, 0, 0> }
light_source { <0, 1000, -1000> color rgb z parallel point_at <0, 0, 0> }
#ifndef (CASE) #declare CASE = 0; #end
plane { -z, 0
  texture {
    pigment { rgb 1 }
    finish { ambient 0 diffuse 1 brilliance 1 specular 0 phong 0 }
    normal {
      #switch (CASE)
        #case (0) bumps 0.5 #break
        #case (1) dents 0.8 #break
        #case (2) wrinkles 0.6 #break
        #case (3) ripples 0.5 #break
        #case (4) waves 0.5 frequency 2 #break
        #case (5) quilted 0.5 scale 0.7 #break
        #case (6) granite 0.3 #break
        #case (7) bozo 0.7 scale 0.5 #break
        #case (8) marble 0.5 turbulence 0.3 #break
        #case (9) onion 0.4 accuracy 0.05 #break
        #case (10) bumps 0.5 scale <1, 2, 1> rotate z * 30 #break
        #case (11) gradient x 0.6 sine_wave frequency 1.5 #break
      #end
    }
  }
}
