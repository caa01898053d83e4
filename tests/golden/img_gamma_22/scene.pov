// Image files in a gamma 2.2 working space (assumed_gamma 2.2 under #version 3.7): decoded with
// the file's gamma, then encoded for the working space; bump maps stay raw.
#version 3.7;
global_settings { assumed_gamma 2.2 }
camera { orthographic location <1.5, 1, -5> look_at <1.5, 1, 0> right 3*x up 2*y }
light_source { <-10, 10, -10> rgb 1 }
#declare D = "../../images/";
#declare F = finish { ambient 1 diffuse 0 };
box { <0.05, 1.05, 0>, <0.95, 1.95, 0.1> pigment { image_map { png concat(D, "rgb8.png") } scale 0.9 translate <0.05, 1.05, 0> } finish { F } }
box { <1.05, 1.05, 0>, <1.95, 1.95, 0.1> pigment { image_map { png concat(D, "rgb8_linear.png") } scale 0.9 translate <1.05, 1.05, 0> } finish { F } }
box { <2.05, 1.05, 0>, <2.95, 1.95, 0.1> pigment { image_map { ppm concat(D, "rgb.ppm") } scale 0.9 translate <2.05, 1.05, 0> } finish { F } }
box { <0.05, 0.05, 0>, <0.95, 0.95, 0.1> pigment { image_map { jpeg concat(D, "rgb.jpg") gamma 1.8 } scale 0.9 translate <0.05, 0.05, 0> } finish { F } }
box { <1.05, 0.05, 0>, <1.95, 0.95, 0.1> pigment { image_pattern { png concat(D, "grey8.png") } color_map { [0 rgb <0, 0, 0.5>] [1 rgb <1, 0.8, 0>] } scale 0.9 translate <1.05, 0.05, 0> } finish { F } }
box { <2.05, 0.05, 0>, <2.95, 0.95, 0.1> pigment { rgb 0.7 }
  normal { bump_map { png concat(D, "grey8.png") bump_size 4 } scale 0.9 translate <2.05, 0.05, 0> }
  finish { ambient 0.2 diffuse 0.8 } }
