// `repeat` and `offset` in image blocks: a material_map repeated 3x2 and shifted, one with once
// (only the first repeat shows), a spherical material_map repeated around the sphere, and an
// image_map and a bump_map with repeat and offset.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.2, -5.2> look_at <0, 0.2, 0> right x * 4/3 }
light_source { <-4, 6, -5> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
#declare D = "../../images/";
#declare A = texture { pigment { rgb <1, 0.2, 0.1> } finish { phong 0.8 } }
#declare B = texture { pigment { checker rgb 1 rgb 0 scale 0.05 } }
#declare C = texture { pigment { rgb <0.1, 0.4, 1> } normal { bumps 0.5 scale 0.05 } }
box { <-2.6, 0.25, 0>, <-0.7, 1.6, 0.1>
  texture { material_map { png concat(D, "palette.png") repeat <3, 2> offset <0.25, 0.5>
      texture { A } texture { B } texture { C } }
    scale <1.9, 1.35, 1> translate <-2.6, 0.25, 0> } }
box { <-2.6, -1.2, 0>, <-0.7, 0.05, 0.1>
  texture { material_map { png concat(D, "rgb8.png") once repeat <2, 1.5> offset <-0.1, 0.2>
      texture { A } texture { B } texture { C } texture { A finish { ambient 0.6 } } }
    scale <1.9, 1.25, 1> translate <-2.6, -1.2, 0> } }
sphere { <0.2, 0.2, 0>, 0.8
  texture { material_map { png concat(D, "palette.png") map_type 1 repeat <4, 2> offset 0.3
      texture { C } texture { A } texture { B } }
    rotate y * 30 translate <0.2, 0.2, 0> } }
box { <1.3, 0.25, 0>, <2.8, 1.6, 0.1>
  pigment { image_map { png concat(D, "rgb8.png") repeat <2.5, 2> offset <0.1, 0.3> }
    scale <1.5, 1.35, 1> translate <1.3, 0.25, 0> } }
box { <1.3, -1.2, 0>, <2.8, 0.05, 0.1>
  pigment { rgb 0.8 }
  normal { bump_map { png concat(D, "grey8.png") repeat <3, 3> offset <0.5, 0> bump_size 3 }
    scale <1.5, 1.25, 1> translate <1.3, -1.2, 0> } }
plane { y, -1.2 pigment { rgb 0.6 } }
