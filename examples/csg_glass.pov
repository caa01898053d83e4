// CSG and glass: a die made from an intersection of a box and a sphere with
// its pips cut out by a difference, next to a glass lens that bends the
// checkerboard behind it.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }

camera { location <0, 3, -7> look_at <0, 0.8, 0> angle 45 right x*image_width/image_height }
light_source { <-4, 8, -6> color rgb 1 }
light_source { <5, 4, -7> color rgb 0.4 }
background { color rgb <0.2, 0.25, 0.3> }

plane { y, 0 pigment { checker color rgb 1 color rgb <0.1, 0.3, 0.6> } }
plane { z, 4 pigment { checker color rgb 1 color rgb <0.6, 0.2, 0.1> } }

#declare Pip = sphere { 0, 0.17 };
difference {
  intersection {
    box { -1, 1 }
    sphere { 0, 1.4 }
  }
  object { Pip translate <0, 1, 0> }
  object { Pip translate <0.45, 0.45, -1> }
  object { Pip translate <-0.45, -0.45, -1> }
  object { Pip translate <0, 0, -1> }
  pigment { color rgb <0.95, 0.95, 0.9> }
  finish { phong 0.5 reflection 0.05 }
  rotate y*25
  translate <-1.6, 1, 0>
}

intersection {
  sphere { <0, 0, -1.6>, 2 }
  sphere { <0, 0, 1.6>, 2 }
  pigment { color rgbf <0.95, 1, 0.95, 0.95> }
  finish { reflection { 0, 0.5 fresnel } phong 1 phong_size 200 conserve_energy }
  interior { ior 1.5 }
  translate <1.5, 1.3, 0>
}
