// A box with a sphere cut out of it, lit by two coloured point lights (shadows in both).
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <2.5, 2.5, -3.5>
  look_at <0, 0.5, 0>
  right x * 4/3
}

light_source { <4, 6, -2> color rgb <1, 0.9, 0.7> }
light_source { <-5, 3, -3> color rgb <0.3, 0.4, 0.7> }

background { color rgb 0.05 }

plane {
  y, 0
  pigment { color rgb <0.6, 0.6, 0.55> }
}

difference {
  box { <-1, 0, -1>, <1, 1.5, 1> }
  sphere { <0.6, 1.4, -0.6>, 0.9 }
  pigment { color rgb <0.2, 0.6, 0.3> }
  finish { ambient 0.05 diffuse 0.8 specular 0.4 roughness 0.02 }
}
