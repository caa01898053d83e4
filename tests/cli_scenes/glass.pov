// Everything the quality levels switch: a lit and shadowed floor with a bump normal, a mirror ball,
// a glass ball (refraction) and a filtered pane (transmission), two lights (one an area light), and
// a quick_color on the floor (shown at +Q5 and below).
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 }
camera { location <0, 2.5, -7> look_at <0, 0.8, 0> angle 50 right x*4/3 }
light_source { <-5, 10, -8> color rgb 0.8 }
light_source { <6, 6, -4> color rgb 0.5 area_light <1.5, 0, 0>, <0, 0, 1.5>, 4, 4 }
background { color rgb <0.2, 0.3, 0.5> }
plane { y, 0
  pigment { checker color rgb 0.9 color rgb <0.2, 0.5, 0.2> quick_color rgb <0.8, 0.4, 0.2> }
  normal { bumps 0.6 scale 0.3 }
  finish { ambient 0.15 diffuse 0.8 }
}
sphere { <-1.6, 1, 0.5>, 1
  pigment { color rgb <0.9, 0.9, 1> }
  finish { ambient 0.05 diffuse 0.2 reflection 0.7 phong 0.8 }
}
sphere { <0.9, 0.9, -0.3>, 0.9
  pigment { color rgbf <1, 0.95, 0.9, 0.9> }
  finish { ambient 0 diffuse 0.1 phong 1 }
  interior { ior 1.5 }
}
box { <1.9, 0, 1>, <3.2, 2.2, 1.1>
  pigment { color rgbt <0.3, 0.6, 1, 0.6> }
  finish { ambient 0.2 diffuse 0.5 }
}
