// Ambient with ambient_light, emission, diffuse, brilliance and backside diffuse.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
global_settings { ambient_light rgb <1, 0.8, 0.6> }
light_source { <-5, 10, -8> color rgb 1 }
plane { y, 0 pigment { color rgb 0.7 } }
sphere { <-2.2, 1, 0>, 0.7 pigment { color rgb <1, 0.5, 0.2> } finish { ambient 0.4 diffuse 0.4 } }
sphere { <-0.75, 1, 0>, 0.7 pigment { color rgb <1, 0.5, 0.2> } finish { ambient 0 diffuse 0.8 brilliance 4 } }
sphere { <0.75, 1, 0>, 0.7 pigment { color rgb <1, 0.5, 0.2> } finish { ambient 0 emission rgb <0.1, 0.3, 0.1> diffuse 0.5 } }
box { <1.6, 0.3, -0.02>, <2.8, 1.7, 0.02> rotate y*-40 pigment { color rgb 1 } finish { diffuse 0.5, 0.4 } }
