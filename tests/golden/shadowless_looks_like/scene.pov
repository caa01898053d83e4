// A shadowless fill light (no highlights) and a light that looks like a small glowing sphere.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
plane { y, 0 pigment { color rgb 0.8 } }
sphere { <-1, 0.8, 0>, 0.8 pigment { color rgb <0.4, 0.7, 1> } finish { phong 1 } }
light_source { <-4, 6, -6> color rgb 0.5 shadowless }
light_source { <1.2, 1.2, -0.5> color rgb <1, 0.8, 0.5>
  looks_like { sphere { 0, 0.2 pigment { color rgb <1, 0.9, 0.6> } finish { ambient 1 diffuse 0 } } } }
