// A mesh declared once and placed three times; one triangle has its own texture.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
light_source { <-5, 10, -8> color rgb 1 }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.5 } }
#declare T_Red = texture { pigment { color rgb <1, 0.1, 0.1> } }
#declare Pyramid = mesh {
  triangle { <-0.6, 0, -0.6>, <0.6, 0, -0.6>, <0, 1.2, 0> }
  triangle { <0.6, 0, -0.6>, <0.6, 0, 0.6>, <0, 1.2, 0> texture { T_Red } }
  triangle { <0.6, 0, 0.6>, <-0.6, 0, 0.6>, <0, 1.2, 0> }
  triangle { <-0.6, 0, 0.6>, <-0.6, 0, -0.6>, <0, 1.2, 0> }
  pigment { color rgb <0.9, 0.8, 0.3> }
}
object { Pyramid translate x*-1.8 }
object { Pyramid rotate y*30 }
object { Pyramid scale 1.3 rotate y*-20 translate <1.8, 0, 0.5> }
