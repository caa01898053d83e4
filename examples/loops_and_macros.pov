// The language at work: a macro builds a ring of pillars, #for and #while
// loops place them, rand() jitters their colours the same way every run.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera { location <0, 6, -11> look_at <0, 1, 0> angle 50 right x*image_width/image_height }
light_source { <5, 12, -8> color rgb 1 }
light_source { <-9, 7, -2> color rgb 0.3 }
background { color rgb <0.55, 0.65, 0.8> }

#declare Stream = seed(1979);

#macro Pillar(Height, Colour)
  union {
    cylinder { 0, y*Height, 0.3 }
    sphere { y*Height, 0.45 }
    pigment { color Colour }
    finish { phong 0.6 phong_size 60 }
  }
#end

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.6 } }

#declare N = 12;
#for (I, 0, N - 1)
  #local Angle = I * 360 / N;
  #local Tint = <rand(Stream), rand(Stream), rand(Stream)> * 0.6 + 0.3;
  object { Pillar(1 + mod(I, 3) * 0.8, rgb Tint) translate x*4 rotate y*Angle }
#end

// A little stack in the middle, built with #while.
#declare Level = 0;
#while (Level < 4)
  box { <-1, 0, -1>, <1, 0.4, 1> scale (1 - Level*0.2) translate y*Level*0.4
        pigment { color rgb <1, 0.8 - Level*0.15, 0.3> } }
  #declare Level = Level + 1;
#end
