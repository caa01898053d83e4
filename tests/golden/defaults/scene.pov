// #default finish and pigment apply to later objects, including declared ones placed after.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
light_source { <-5, 10, -8> color rgb 1 }
#declare Ball = sphere { 0, 0.6 };
plane { y, 0 pigment { color rgb 0.7 } }
object { Ball translate <-2, 1, 0> }
#default { finish { ambient 0.3 diffuse 0.5 phong 0.6 } }
#default { pigment { color rgb <0.2, 0.7, 0.3> } }
object { Ball translate <-0.7, 1, 0> }
sphere { <0.7, 1, 0>, 0.6 pigment { color rgb <0.9, 0.5, 0.1> } }
sphere { <2, 1, 0>, 0.6 }
