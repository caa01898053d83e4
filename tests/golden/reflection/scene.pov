// A mirror sphere between a blue and a yellow sphere, on a striped floor.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 5 }

camera {
  location <0, 1.2, -5>
  look_at <0, 0.8, 0>
  right x * 4/3
}

light_source { <2, 6, -5> color rgb 1 }

background { color rgb <0.6, 0.7, 0.9> }

plane {
  y, 0
  pigment { gradient x color_map { [0.5 color rgb 0.8] [0.5 color rgb 0.3] } }
  finish { ambient 0.1 diffuse 0.7 }
}

sphere {
  <0, 1, 0>, 1
  pigment { color rgb 0.05 }
  finish { ambient 0 diffuse 0.1 reflection 0.8 phong 1 phong_size 80 }
}

sphere { <-2.1, 0.6, 0.5>, 0.6 pigment { color rgb <0.1, 0.2, 0.9> } finish { ambient 0.1 diffuse 0.8 } }
sphere { <2.1, 0.6, 0.5>, 0.6 pigment { color rgb <0.9, 0.8, 0.1> } finish { ambient 0.1 diffuse 0.8 } }
