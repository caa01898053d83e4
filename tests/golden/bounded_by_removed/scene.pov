// bounded_by on simple objects: POV-Ray removes the bound (Remove_Bounds) but keeps its box as the
// object's bounding box, so rays that miss the box miss the object, while hits outside it stay.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
light_source { <-5, 10, -8> color rgb 1 }
plane { y, 0 pigment { color rgb 0.7 } }
sphere { <-1.2, 1, 0>, 1 bounded_by { box { <-2.2, 0, -1>, <-0.2, 1.3, 1> } }
  pigment { color rgb <1, 0.4, 0.3> } }
// A bound larger than the object changes nothing.
sphere { <1.3, 0.8, 0>, 0.8 bounded_by { sphere { <1.3, 0.8, 0>, 1.5 } }
  pigment { color rgb <0.3, 0.5, 1> } }
// A plane bounded by a box: only rays that meet the box can see it.
plane { z, 3 bounded_by { box { <-1, 0, 2>, <1, 1.5, 4> } } pigment { color rgb <0.4, 0.9, 0.4> } }
