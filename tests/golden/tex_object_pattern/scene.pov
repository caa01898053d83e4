// The object pattern (its default colours: blue outside, green inside) with a CSG difference, a
// sphere, a transformed box and a union, in pigments and under pattern transforms.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.5, 0> right x * 4/3 }
light_source { <-4, 6, -5> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
plane { y, 0 pigment { object { difference { cylinder { <0, -1, 0>, <0, 1, 0>, 1.5 } cylinder { <0, -2, 0>, <0, 2, 0>, 1 } } } } }
sphere { <-1.3, 1, 0>, 0.9 pigment { object { sphere { <-1.2, 1.2, -0.8>, 0.4 } } } }
sphere { <1.3, 1, 0>, 0.9 pigment { object { box { -0.5, 0.5 rotate <30, 40, 0> } } scale 1.4 translate <1.3, 1, -0.3> } finish { phong 0.8 } }
box { <-0.5, 0, -2>, <0.5, 0.6, -1.4> pigment { object { union { sphere { <-0.1, 0.3, -2>, 0.25 } sphere { <0.3, 0.2, -2>, 0.2 } } } } }
