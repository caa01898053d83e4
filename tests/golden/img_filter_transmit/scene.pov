// filter and transmit of image maps over a striped wall: per palette entry, `all` on a palette
// image and on a true-colour image, and the alpha channel of an RGBA PNG.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { orthographic location <2, 1, -5> look_at <2, 1, 0> right 4*x up 2*y }
light_source { <0, 0, -20> rgb 1 }
#declare D = "../../images/";
#declare F = finish { ambient 0.6 diffuse 0.4 };
plane { z, 1 pigment { gradient x color_map { [0.5 rgb <0.9, 0.2, 0.1>] [0.5 rgb <0.1, 0.3, 0.9>] } scale 0.3 } finish { F } }
#macro Quad(Col, Row, Pig)
  box { <0, 0, 0>, <1, 1, 0.01> pigment { Pig } finish { F }
    scale 0.9 translate <Col + 0.05, 1.05 - Row, 0> }
#end
Quad(0, 0, pigment { image_map { png concat(D, "palette.png") filter 0, 0.8 transmit 1, 0.6 } })
Quad(1, 0, pigment { image_map { png concat(D, "palette.png") filter all 0.5 } })
Quad(2, 0, pigment { image_map { png concat(D, "palette.png") transmit all 0.7 } })
Quad(3, 0, pigment { image_map { png concat(D, "rgba8.png") } })
Quad(0, 1, pigment { image_map { png concat(D, "rgb8.png") transmit all 0.5 } })
Quad(1, 1, pigment { image_map { png concat(D, "rgb8.png") filter all 0.6 } })
Quad(2, 1, pigment { image_map { gif concat(D, "rgb.gif") filter 3, 1.0 transmit 5, 0.8 } })
Quad(3, 1, pigment { image_map { png concat(D, "rgba8.png") interpolate 2 } })
