// A red sphere on a checkered plane under one white point light.
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 1.5, -4>
  look_at <0, 0.6, 0>
  right x * 4/3
}

light_source { <-3, 5, -4> color rgb 1 }

background { color rgb <0.2, 0.3, 0.5> }

plane {
  y, 0
  pigment { checker color rgb 0.9 color rgb 0.1 }
  finish { diffuse 0.8 ambient 0.1 }
}

sphere {
  <0, 1, 0>, 1
  pigment { color rgb <0.8, 0.1, 0.1> }
  finish { diffuse 0.7 ambient 0.1 phong 0.6 phong_size 40 }
}
