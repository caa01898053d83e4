// material_map: a palette image's indices pick textures (one index past the texture count wraps,
// as POV-Ray counts), a true-colour image's red channel does (times 255, modulo the count), with
// once, map_type and a transform.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.2, -5> look_at <0, 0.2, 0> right x * 4/3 }
light_source { <-4, 6, -5> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
#declare D = "../../images/";
#declare A = texture { pigment { rgb <1, 0.2, 0.1> } finish { phong 0.8 } }
#declare B = texture { pigment { checker rgb 1 rgb 0 scale 0.05 } }
#declare C = texture { pigment { rgb <0.1, 0.4, 1> } normal { bumps 0.5 scale 0.05 } }
box { <-2.6, -1, 0>, <-0.6, 1, 0.1>
  texture { material_map { png concat(D, "palette.png") texture { A } texture { B } texture { C } }
    scale <2, 2, 1> translate <-2.6, -1, 0> } }
box { <-0.4, -1, 0>, <1.6, 1, 0.1>
  texture { material_map { png concat(D, "rgb8.png") texture { A } texture { B } texture { C } texture { A finish { ambient 0.6 } } }
    scale <2, 2, 1> translate <-0.4, -1, 0> } }
sphere { <2.3, 0.2, 0>, 0.6
  texture { material_map { png concat(D, "palette.png") map_type 1 once texture { C } texture { A } }
    rotate y * 30 translate <2.3, 0.2, 0> } }
plane { y, -1 pigment { rgb 0.6 } }
