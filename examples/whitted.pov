// Spheres & Checkerboard: a recreation of Turner Whitted's 1979 scene
// ("An Improved Illumination Model for Shaded Display"): a mirrored sphere
// behind a hollow glass sphere, floating over a red and yellow checkerboard.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }

camera {
  location <0, 1.7, -6.5>
  look_at  <0.3, 1.0, 0>
  angle 42
  right x*image_width/image_height
}

light_source { <-8, 12, -10> color rgb 1 }
light_source { <6, 8, -4> color rgb 0.35 shadowless }

background { color rgb <0.30, 0.50, 0.95> }

// The checkerboard.
plane {
  y, 0
  pigment { checker color rgb <0.95, 0.08, 0.04> color rgb <1.0, 0.85, 0.10> scale 1.25 }
  finish { ambient 0.2 diffuse 0.8 }
}

// The mirrored sphere, further back.
sphere {
  <1.3, 1.35, 2.4>, 1.1
  pigment { color rgb 0.15 }
  finish { ambient 0 diffuse 0.25 reflection 0.75 phong 0.9 phong_size 120 }
}

// The glass sphere: a thin shell of glass around air, as in the original.
difference {
  sphere { 0, 0.9 }
  sphere { 0, 0.84 }
  translate <-0.7, 1.0, 0>
  pigment { color rgbf <1, 1, 1, 0.96> }
  finish { ambient 0 diffuse 0.02 reflection { 0.02, 0.6 fresnel } phong 1 phong_size 250 conserve_energy }
  interior { ior 1.5 }
}
