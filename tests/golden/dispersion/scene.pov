// Dispersion: refractions split into spectral bands, each with its own ior, tinted by its hue.
// A wedge (intersection of planes) with strong dispersion fans white stripes into colours; behind it a
// sphere with a different dispersion and sample count refracts the band rays again (band rays do not
// split twice); a sphere inside a dispersive box exercises the interior-to-interior ratio.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
camera { location <0, 0.6, -6> look_at <0, 0.3, 0> angle 45 right x*4/3 }
light_source { <-20, 30, -40> color rgb 1 }
background { rgb <0.05, 0.05, 0.08> }
plane { z, 3 pigment { gradient x color_map { [0.45 rgb 0.02] [0.5 rgb 1] [0.6 rgb 1] [0.65 rgb 0.02] } scale 0.6 }
  finish { ambient 1 diffuse 0 } }
plane { y, -1.2 pigment { checker color rgb 0.9 color rgb 0.1 scale 0.5 } finish { ambient 0.4 diffuse 0.6 } }
intersection {
  plane { x, 0 rotate z*-25 }
  plane { -x, 0 rotate z*25 }
  plane { y, 1.2 }
  plane { -y, 0.9 }
  plane { z, 0.3 }
  plane { -z, 0.3 }
  pigment { color rgbf <1, 1, 1, 1> }
  finish { ambient 0 diffuse 0 specular 0.5 roughness 0.002 reflection { 0.05 } }
  interior { ior 1.5 dispersion 1.4 dispersion_samples 9 }
  translate <-1.5, 0, 0>
}
sphere { <0.1, 0.2, 1.2>, 0.7
  pigment { color rgbf <1, 1, 1, 1> }
  finish { ambient 0 diffuse 0 reflection { 0.1, 1 fresnel } conserve_energy }
  interior { ior 1.4 dispersion 1.2 dispersion_samples 5 }
}
box { <0.9, -1.1, -0.6>, <2.3, 0.9, 0.6>
  pigment { color rgbf <1, 1, 1, 0.95> }
  finish { ambient 0 diffuse 0 reflection { 0.05 } }
  interior { ior 1.3 dispersion 1.1 }
}
sphere { <1.6, -0.1, 0>, 0.5
  pigment { color rgbf <1, 1, 1, 1> }
  finish { ambient 0 diffuse 0 }
  interior { ior 1.6 dispersion 1.3 dispersion_samples 4 }
}
