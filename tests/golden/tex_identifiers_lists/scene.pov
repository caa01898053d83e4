// Pigment, normal and finish identifiers written straight in a texture (`texture { P N F }`, after a
// texture identifier too), which replace those parts of the texture they start from; object
// patterns with texture, normal and colour entries inside their braces.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.2, -6> look_at <0, 0.6, 0> right x * 4/3 }
light_source { <-4, 6, -5> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
#default { finish { ambient 0.3 } }
#declare P = pigment { checker color rgb <1, 0.2, 0.1> color rgb <0.9, 0.9, 0.6> scale 0.3 }
#declare N = normal { bumps 0.6 scale 0.15 }
#declare F = finish { phong 0.9 diffuse 0.8 ambient 0.05 }
#declare T = texture { pigment { rgb <0.2, 0.8, 0.3> } finish { specular 0.6 ambient 0.15 } }
sphere { <-2.3, 0.8, 0>, 0.75 texture { P } }
sphere { <-0.8, 0.8, 0>, 0.75 texture { P N F } }
sphere { <0.7, 0.8, 0>, 0.75 texture { T N scale 2 } }
box { <1.6, 0, -0.7>, <3, 1.5, 0.7>
  texture { object { sphere { <2.3, 0.75, -0.7>, 0.55 }
    texture { pigment { rgb <1, 1, 0> } finish { phong 1 } } texture { T } } } }
plane { y, 0
  pigment { object { cylinder { <0, -1, 0>, <0, 1, 0>, 1.5 } color rgb 0.8, color rgb <0.3, 0.3, 0.8> } }
  normal { object { box { <-4, -1, -3>, <0, 1, -1> } normal { granite 0.3 scale 0.5 } normal { bumps 0.8 scale 0.1 } } }
}
