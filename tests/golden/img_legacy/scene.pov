// A scene without #version or assumed_gamma (POV-Ray 3.6 rules, no gamma handling): image
// texels are used as stored, including the gAMA chunk file.
global_settings { }
camera { orthographic location <1.5, 0.5, -5> look_at <1.5, 0.5, 0> right 3*x up y }
#declare D = "../../images/";
#declare F = finish { ambient 1 diffuse 0 };
box { <0.05, 0.05, 0>, <0.95, 0.95, 0.1> pigment { image_map { png concat(D, "rgb8.png") } scale 0.9 translate <0.05, 0.05, 0> } finish { F } }
box { <1.05, 0.05, 0>, <1.95, 0.95, 0.1> pigment { image_map { png concat(D, "rgb8_linear.png") } scale 0.9 translate <1.05, 0.05, 0> } finish { F } }
box { <2.05, 0.05, 0>, <2.95, 0.95, 0.1> pigment { image_map { gif concat(D, "rgb.gif") } scale 0.9 translate <2.05, 0.05, 0> } finish { F } }
