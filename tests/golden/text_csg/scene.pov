// Text in CSG: cyrvetic letters with a box cut out of them, crystal letters intersected with a
// sphere, and a glass-free union with a transformed copy (inside tests of glyphs in every operation).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <1.5, 1.6, -3.4> look_at <1.5, 0.4, 0> angle 52 }
light_source { <-4, 7, -6> color rgb 1 }
light_source { <5, 4, -6> color rgb 0.5 }
plane { y, -0.05 pigment { rgb <0.6, 0.65, 0.7> } }
difference {
  text { ttf "cyrvetic.ttf" "RoQ8" 0.6, 0 scale 1.1 }
  box { <-1, 0.35, -1>, <5, 0.6, 0.3> }
  pigment { rgb <0.2, 0.5, 0.9> } finish { phong 0.4 }
  rotate -20*y
}
intersection {
  text { ttf "crystal.ttf" "Ab" 1, 0 }
  sphere { <0.6, 0.4, 0.1>, 0.62 }
  pigment { rgb <0.9, 0.8, 0.2> }
  translate <2.2, 0.0, -0.6>
}
