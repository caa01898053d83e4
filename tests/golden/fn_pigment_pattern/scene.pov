// Function patterns that call pigment functions (`P(x, y, z).red`, `.gray`) and transform
// functions, and an image_map with `gamma srgb`.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5> look_at <0, 0.8, 0> right x * 4/3 }
light_source { <-4, 6, -5> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
#declare P = function { pigment { bozo color_map { [0 rgb 0] [1 rgb <1, 0.6, 0.2>] } scale 0.4 } }
#declare Q = function { pigment { gradient y color_map { [0 rgb 0] [1 rgb 1] } } }
#declare T = function { transform { rotate <0, 0, 30> scale 2 } }
plane { z, 2
  pigment { function { P(x, y, z).gray * 0.7 + 0.3 * P(x * 3, y, z).red }
    color_map { [0 rgb <0.1, 0.2, 0.6>] [1 rgb <1, 0.9, 0.3>] } }
  finish { ambient 0.4 }
}
sphere { <-1.4, 0.9, 0>, 0.9
  pigment { function { Q(T(x, y, z).x, T(x, y, z).y, z).red } color_map { [0 rgb <0.8, 0.1, 0.1>] [1 rgb 1] } }
}
box { <0.5, 0.2, -0.5>, <2.2, 1.9, 0>
  pigment { image_map { png "../../images/rgb8.png" gamma srgb interpolate 2 } scale <1.7, 1.7, 1> translate <0.5, 0.2, 0> }
  finish { ambient 0.6 diffuse 0.4 }
}
plane { y, 0 pigment { rgb 0.7 } }
