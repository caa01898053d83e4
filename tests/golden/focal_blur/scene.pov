// Focal blur: spheres at three depths over a checker plane, focused on the middle one.
#version 3.7;
global_settings { assumed_gamma 1 }
camera {
  location <0, 1.6, -6>
  look_at <0, 0.8, 0>
  angle 45
  aperture 0.6
  blur_samples 48
  focal_point <0, 0.8, 0>
}
light_source { <-4, 8, -6> color rgb 1 }
light_source { <5, 4, -3> color rgb 0.4 shadowless }
plane { y, 0 pigment { checker color rgb <0.9, 0.9, 0.85> color rgb <0.15, 0.2, 0.4> } }
sphere { <-1.6, 0.7, -2.2>, 0.7 pigment { color rgb <0.9, 0.2, 0.1> } finish { specular 0.5 } }
sphere { <0, 0.8, 0>, 0.8 pigment { color rgb <0.2, 0.8, 0.3> } finish { specular 0.5 } }
sphere { <1.8, 1.0, 4>, 1.0 pigment { color rgb <0.2, 0.4, 0.9> } finish { specular 0.5 } }
box { <-3, 0, 7>, <3, 3, 7.5> pigment { checker color rgb 1 color rgb 0 scale 0.5 } }
