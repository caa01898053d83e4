// cubic (a monkey saddle clipped by a sphere), poly order 5 (a pod, clipped_by), poly order
// 6 (a rounded cube, rotated and scaled), and a poly in a difference and under inverse.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 4, -9> look_at <0, 0.2, 0> angle 45 }
light_source { <6, 12, -8> color rgb 1 }
light_source { <-8, 5, -3> color rgb 0.4 }
background { rgb <0.15, 0.2, 0.3> }
plane { y, -1.5 pigment { checker rgb 0.9 rgb 0.5 } }

// monkey saddle x³ − 3xz² − y = 0
cubic { <1, 0, 0, 0, 0, 0, 0, -3, 0, 0, 0, 0, 0, 0, 0, -1, 0, 0, 0, 0>
  clipped_by { sphere { 0, 1 } }
  pigment { rgb <0.3, 0.8, 0.35> } finish { phong 0.5 }
  double_illuminate
  scale 1.3 rotate <-20, 20, 0> translate <-2.8, 0.3, 0> }

// y² + z² − ½(1−x²)²(x+1.2) = 0: a pod along x from −1 to 1
poly { 5,
  <-0.5, 0, 0, -0.6, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1.2,
   0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -0.5, 0, 0, 0, 0, 0,
   0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, -0.6>
  sturm
  clipped_by { box { <-1, -1, -1>, <1, 1, 1> } }
  pigment { rgb <1, 0.4, 0.25> } finish { phong 0.6 }
  scale 1.2 rotate <0, 0, 80> translate <-0.3, 0, -1.2> }

// x⁶ + y⁶ + z⁶ = 1 with a sphere taken out of a corner
#declare Cube6 = poly { 6,
  <1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
   0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
   0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0,
   0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0,
   0, 0, 0, -1>
  sturm }
difference {
  object { Cube6 }
  sphere { <-1, 1, -1>, 0.9 }
  pigment { rgb <0.4, 0.55, 1> } finish { phong 0.6 }
  scale <0.9, 0.9, 1.2> rotate <0, 35, 0> translate <1.6, -0.4, 0.8> }

// the inverse of a small rounded cube, intersected with a sphere: a hollow shell
intersection {
  object { Cube6 inverse }
  sphere { 0, 1.25 }
  pigment { rgb <1, 0.85, 0.3> } finish { phong 0.4 }
  scale 0.55 rotate <30, 30, 0> translate <3.1, 0.2, -0.8> }
