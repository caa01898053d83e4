// once (clear outside the unit square, showing the pigment below) and interpolate 2 and 4, on
// planar image maps.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { orthographic location <1.5, 1, -5> look_at <1.5, 1, 0> right 3*x up 2*y }
#declare Img = "../../images/rgb8.png";
#declare F = finish { ambient 1 diffuse 0 };
// Left: once, scaled to half the square, over a checker.
box { <0, 0, 0>, <1, 2, 0.1>
  texture { pigment { checker rgb <0.2, 0.2, 0.6>, rgb <0.9, 0.9, 0.5> scale 0.25 } finish { F } }
  texture { pigment { image_map { png Img once } scale 0.5 translate <0.2, 0.7, 0> } finish { F } } }
// Middle: bilinear; right: normalized distance (top) and none (bottom).
box { <1.05, 0, 0>, <1.95, 2, 0.1>
  pigment { image_map { png Img interpolate 2 } scale <0.9, 2, 1> translate x*1.05 } finish { F } }
box { <2.05, 1, 0>, <2.95, 2, 0.1>
  pigment { image_map { png Img interpolate 4 } scale 0.9 translate <2.05, 1, 0> } finish { F } }
box { <2.05, 0, 0>, <2.95, 0.95, 0.1>
  pigment { image_map { png Img } scale 0.9 translate <2.05, 0, 0> } finish { F } }
