// The language builds the scene: a macro with a by-reference counter, #while and #switch, arrays and rand.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
light_source { <-5, 10, -8> color rgb 1 }
plane { y, 0 pigment { color rgb 0.8 } }
#declare Colours = array[3] { rgb <1, 0.3, 0.2>, rgb <0.2, 0.8, 0.3>, rgb <0.2, 0.4, 1> };
#declare R = seed(42);
#declare Count = 0;
#macro Place(P, Counter)
  #switch (mod(Counter, 3))
    #case (0) sphere { P, 0.3 } #break
    #case (1) box { P - 0.25, P + 0.25 } #break
    #else cylinder { P, P + y*0.6, 0.2 }
  #end
  #declare Counter = Counter + 1;
#end
#declare I = 0;
#while (I < 5)
  #declare J = 0;
  #while (J < 3)
    object { Place(<I - 2, 0.3, J>, Count) pigment { Colours[mod(I + J, 3)] } translate y*rand(R)*0.5 }
    #declare J = J + 1;
  #end
  #declare I = I + 1;
#end
#if (Count != 15) #error "by-reference macro argument did not count" #end
