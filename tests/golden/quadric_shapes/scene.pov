// quadric: an ellipsoid with a mixed term (rotated, scaled), a hyperboloid of one sheet clipped by a
// box, a paraboloid cut by clipped_by, and a quadric cylinder drilled out of a box (difference).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 4, -9> look_at <0, 0.3, 0> angle 45 }
light_source { <6, 12, -8> color rgb 1 }
light_source { <-8, 5, -3> color rgb 0.4 }
background { rgb <0.15, 0.2, 0.3> }
plane { y, -1.5 pigment { checker rgb 0.9 rgb 0.5 } }

// 1: ellipsoid x² + 4y² + 2z² + 0.5xy = 1
quadric { <1, 4, 2>, <0.5, 0, 0>, <0, 0, 0>, -1
  pigment { rgb <1, 0.35, 0.2> } finish { phong 0.7 specular 0.3 }
  rotate <0, 30, 20> scale <1.2, 1.5, 1> translate <-3, 0.2, 0.5> }

// 2: hyperboloid of one sheet x² − y² + z² = 0.3, clipped to a box
quadric { <1, -1, 1>, <0, 0, 0>, <0, 0, 0>, -0.3
  clipped_by { box { <-2, -1.2, -2>, <2, 1.2, 2> } }
  pigment { rgb <0.3, 0.8, 0.35> } finish { phong 0.5 }
  scale 0.7 rotate <0, 0, 15> translate <-0.6, 0.2, -0.5> }

// 3: paraboloid y = x² + z², cut at y = 1.6 (open, so its inside shows)
quadric { <1, 0, 1>, <0, 0, 0>, <0, -1, 0>, 0
  clipped_by { plane { y, 1.6 } }
  pigment { rgb <0.3, 0.5, 1> } finish { phong 0.4 }
  translate <1.7, -1.3, 0> }

// 4: a box with a quadric cylinder (x² + z² ≤ 0.2) drilled through it
difference {
  box { <-0.6, -0.6, -0.6>, <0.6, 0.6, 0.6> }
  quadric { <1, 0, 1>, <0, 0, 0>, <0, 0, 0>, -0.2 }
  pigment { rgb <1, 0.85, 0.3> } finish { phong 0.3 }
  rotate <35, 25, 0> translate <3.4, 0, 1.5> }
