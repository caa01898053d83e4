// No #version and no assumed_gamma: POV-Ray's legacy mode writes the colours linearly, and uses the legacy opacity formula.
global_settings { }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
light_source { <-5, 10, -8> color rgb 1 }
background { color rgb <0.5, 0.2, 0.01> }
plane { y, 0 pigment { checker color rgb 0.8 color rgb 0.3 } }
sphere { <-1, 1, 0>, 0.8 pigment { color rgb <0.2, 0.5, 0.9> } finish { phong 0.5 } }
sphere { <1, 1, 0>, 0.8 pigment { color rgbf <0.5, 0.5, 0.5, 0.5> } finish { ambient 1 diffuse 0 } }
