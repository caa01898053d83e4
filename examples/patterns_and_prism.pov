// Patterns, noise and dispersion: a row of textured spheres on a brick floor, lit through a
// dispersive glass block that splits the light into colours on its way to the camera.
// Everything is written here (no include files), so it renders on a machine with only whitted.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }

camera {
  location <0, 2.6, -7.5>
  look_at  <0, 0.9, 0>
  angle 48
  right x*image_width/image_height
}

light_source { <-6, 10, -8> color rgb 1 }
light_source { <5, 6, -9> color rgb 0.3 shadowless }

sky_sphere {
  pigment { gradient y color_map { [0 rgb <0.85, 0.88, 1.0>] [1 rgb <0.20, 0.32, 0.75>] } }
}

// The floor: bricks, with a fine bump pattern.
plane {
  y, 0
  pigment {
    brick color rgb 0.75 color rgb <0.55, 0.22, 0.12>
    brick_size <0.8, 0.3, 0.4> mortar 0.03
    rotate x*90
  }
  normal { bumps 0.1 scale 0.03 }
  finish { diffuse 0.8 }
}

// A macro that places one sphere of the row; Pig is any pigment.
#macro Ball(X, Pig)
  sphere { <X, 0.6, 0>, 0.6 pigment { Pig } finish { phong 0.6 phong_size 60 } }
#end

#declare Pigments = array[5] {
  pigment { marble turbulence 0.8 color_map { [0 rgb 0.95] [0.8 rgb <0.5, 0.55, 0.6>] [1 rgb 0.1] } scale 0.5 },
  pigment { wood turbulence 0.08 color_map { [0 rgb <0.85, 0.55, 0.3>] [1 rgb <0.45, 0.2, 0.08>] } scale 0.08 rotate x*70 },
  pigment { granite color_map { [0 rgb 0.9] [0.5 rgb <0.6, 0.5, 0.45>] [1 rgb 0.15] } scale 0.8 },
  pigment { leopard color_map { [0 rgb <1, 0.8, 0.3>] [1 rgb 0.05] } scale 0.06 turbulence 0.3 },
  pigment { spiral1 5 color_map { [0 rgb <0.1, 0.4, 0.9>] [0.5 rgb 1] [1 rgb <0.9, 0.2, 0.2>] } scale 0.3 }
}

#for (I, 0, 4)
  Ball((I - 2) * 1.45, Pigments[I])
#end

// The glass block in front: dispersion splits the refracted light into seven bands.
box {
  <-0.8, 0, -0.3>, <0.8, 0.9, 0.3>
  rotate <0, 25, 0>
  // Lifted 1 cm off the floor: a face lying exactly in the floor's plane is a tie that whitted and
  // POV-Ray break differently (speckle in whitted), so scenes should not rely on it.
  translate <0.7, 0.01, -2.6>
  pigment { color rgbf <1, 1, 1, 0.97> }
  finish { ambient 0 diffuse 0 reflection { 0.03, 0.5 fresnel } phong 0.9 phong_size 200 conserve_energy }
  interior { ior 1.6 dispersion 1.08 dispersion_samples 7 }
}
