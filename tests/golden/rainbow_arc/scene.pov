// Two rainbows (one with an arc and falloff angle) over a plane, seen against the sky and over
// objects at different distances.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -8> look_at <0, 4, 10> angle 90 }
light_source { <0, 30, -40> color rgb 1 }
background { color rgb <0.3, 0.4, 0.6> }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.4 scale 2 } }
sphere { <-4, 2, 20>, 2 pigment { rgb <0.8, 0.3, 0.2> } }
sphere { <5, 3, 200>, 30 pigment { rgb <0.2, 0.6, 0.3> } }
rainbow {
  angle 30 width 8 distance 200 direction <0, -0.2, 1> jitter 0
  arc_angle 120 falloff_angle 60
  color_map { [0 rgbt <1, 0, 0, 1>] [0.1 rgbt <1, 0, 0, 0.4>] [0.35 rgbt <1, 1, 0, 0.4>] [0.55 rgbt <0, 1, 0, 0.4>] [0.8 rgbt <0, 0, 1, 0.4>] [1 rgbt <0.5, 0, 1, 1>] }
}
rainbow {
  angle 44 width 6 distance 1e7 direction <0, -0.2, 1> up <0.2, 1, 0>
  color_map { [0 rgbft <1, 0, 1, 0.5, 0.9>] [0.5 rgbf <0.2, 0.9, 0.9, 0.6>] [1 rgbt <1, 1, 1, 1>] }
}
