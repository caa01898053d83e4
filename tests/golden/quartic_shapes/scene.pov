// quartic: a torus written as a quartic (transformed), a piriform and a lemniscate of Gerono
// (unbounded to POV-Ray, so bounded_by), and an intersection of a quartic with a box (CSG).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 4, -9> look_at <0, 0.2, 0> angle 45 }
light_source { <6, 12, -8> color rgb 1 }
light_source { <-8, 5, -3> color rgb 0.4 }
background { rgb <0.15, 0.2, 0.3> }
plane { y, -1.5 pigment { checker rgb 0.9 rgb 0.5 } }

// (x²+y²+z²+R²−r²)² − 4R²(x²+z²) with R = 1, r = 0.35: K = R²−r²
#declare K = 1 - 0.35*0.35;
quartic {
  <1, 0, 0, 0, 2, 0, 0, 2, 0, 2*K-4, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
   1, 0, 0, 2, 0, 2*K, 0, 0, 0, 0, 1, 0, 2*K-4, 0, K*K>
  sturm
  pigment { rgb <0.2, 0.8, 0.3> } finish { phong 0.6 }
  rotate <-35, 0, 10> translate <-2.6, 0.3, 0> }

// piriform x⁴ − x³ + y² + z² = 0 (a pear along x from 0 to 1)
quartic {
  <1, 0, 0, -1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
   0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 0>
  sturm
  bounded_by { box { <0, -0.5, -0.5>, <1, 0.5, 0.5> } }
  pigment { rgb <1, 0.4, 0.25> } finish { phong 0.6 }
  scale 2 rotate <0, 0, 90> translate <0, -1.3, -1> }

// lemniscate of Gerono x⁴ − x² + y² + z² = 0, bounded and scaled
quartic {
  <1, 0, 0, 0, 0, 0, 0, 0, 0, -1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
   0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 0>
  bounded_by { box { <-1, -0.5, -0.5>, <1, 0.5, 0.5> } }
  pigment { rgb <0.4, 0.55, 1> } finish { phong 0.6 }
  scale <1.3, 1.6, 1.6> rotate <0, -30, 0> translate <1.2, 0.8, 1> }

// a quartic torus cut by a box (intersection) and tilted
intersection {
  quartic {
    <1, 0, 0, 0, 2, 0, 0, 2, 0, 2*K-4, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
     1, 0, 0, 2, 0, 2*K, 0, 0, 0, 0, 1, 0, 2*K-4, 0, K*K>
  }
  box { <-2, -1, -2>, <2, 1, 0.2> }
  pigment { rgb <1, 0.85, 0.3> } finish { phong 0.4 }
  scale 0.8 rotate <-60, 20, 0> translate <3.3, 0, 0.5> }
