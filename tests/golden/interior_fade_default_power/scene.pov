// fade_distance without fade_power (default 0): POV-Ray 3.7 still fades rays leaving the glass,
// by 1/(1 + (d/fd)^0) = 1/2 towards fade_color at any depth, but not shadow rays (which need a
// positive power). Left: power 0; middle: power 2; right: power 1001 with a fade colour.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -6> look_at <0, 0.3, 0> right x * 4/3 }
light_source { <-3, 8, -6> color rgb 1 }
background { rgb <0.3, 0.4, 0.6> }
plane { y, -0.8 pigment { checker rgb 1 rgb 0.3 scale 0.5 } }
sphere { <-1.7, 0.2, 0>, 0.8 pigment { rgbf <1, 1, 1, 1> } finish { ambient 0 diffuse 0 }
  interior { ior 1.3 fade_distance 1 fade_color <0.2, 0.8, 0.3> } }
sphere { <0, 0.2, 0>, 0.8 pigment { rgbf <1, 1, 1, 1> } finish { ambient 0 diffuse 0 }
  interior { ior 1.3 fade_distance 1 fade_power 2 } }
sphere { <1.7, 0.2, 0>, 0.8 pigment { rgbf <1, 1, 1, 1> } finish { ambient 0 diffuse 0 }
  interior { ior 1.3 fade_distance 0.8 fade_power 1001 fade_color <1, 0.5, 0.2> } }
