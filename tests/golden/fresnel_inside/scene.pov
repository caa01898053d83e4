// Fresnel reflection with conserve_energy inside clear glass, seen from a camera inside the half-space
// of the wall plane: POV-Ray then reflects the inner surfaces with the ior ratio 1 (its
// ComputeRelativeIOR divides the innermost interior's ior by the hit one's), so they reflect only
// `reflection`'s minimum. A sphere and a CSG lens; the checkered wall shows the refraction.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
camera { location <0, 0.3, -6> look_at <0, 0.1, 0> angle 40 right x*4/3 }
light_source { <-30, 40, -50> color rgb 1 }
sky_sphere { pigment { gradient y color_map { [0 rgb <0.85, 0.8, 0.7>] [1 rgb <0.25, 0.45, 0.85>] } } }
plane { z, 2.5 pigment { checker color rgb 0.85 color rgb 0.25 scale 0.5 } finish { ambient 0.3 diffuse 0.7 } }
sphere { <-1, 0, 0>, 0.9
  pigment { color rgbf <1, 1, 1, 1> }
  finish { specular 0.7 roughness 0.001 ambient 0 diffuse 0 reflection { 0.2, 1.0 fresnel on } conserve_energy }
  interior { ior 1.5 fade_distance 1.0 fade_power 2 }
}
intersection {
  sphere { <0, 0, -1.2>, 1.5 }
  sphere { <0, 0, 1.2>, 1.5 }
  pigment { color rgbf <0.95, 1, 0.95, 0.95> }
  finish { reflection { 0, 0.5 fresnel } phong 1 phong_size 200 conserve_energy }
  interior { ior 1.5 }
  translate <1.1, 0, 0>
}
