// One quad per image format and gamma rule: png (no gamma chunk, gAMA 1.0, 16 bit, gamma keyword),
// jpeg, tga, ppm, pgm, gif, a palette png, and the type guessed from the extension.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { orthographic location <2, 1.5, -5> look_at <2, 1.5, 0> right 4*x up 3*y }
#macro Quad(Col, Row, Pig)
  box { <0, 0, 0>, <1, 1, 0.1>
    texture { pigment { Pig } finish { ambient 1 diffuse 0 } }
    scale 0.9 translate <Col + 0.05, 2.05 - Row, 0> }
#end
#declare D = "../../images/";
Quad(0, 0, pigment { image_map { png concat(D, "rgb8.png") } })
Quad(1, 0, pigment { image_map { png concat(D, "rgb8_linear.png") } })
Quad(2, 0, pigment { image_map { png concat(D, "rgb16.png") } })
Quad(3, 0, pigment { image_map { png concat(D, "rgb8.png") gamma 1.0 } })
Quad(0, 1, pigment { image_map { jpeg concat(D, "rgb.jpg") } })
Quad(1, 1, pigment { image_map { tga concat(D, "rgb.tga") } })
Quad(2, 1, pigment { image_map { ppm concat(D, "rgb.ppm") } })
Quad(3, 1, pigment { image_map { pgm concat(D, "grey.pgm") } })
Quad(0, 2, pigment { image_map { gif concat(D, "rgb.gif") } })
Quad(1, 2, pigment { image_map { png concat(D, "palette.png") } })
Quad(2, 2, pigment { image_map { concat(D, "rgb.tga") } })
Quad(3, 2, pigment { image_map { png concat(D, "rgb8.png") gamma 2.2 } })
