// Interior fade_distance, fade_power and fade_color tint thick glass.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
global_settings { max_trace_level 10 }
light_source { <-5, 10, -8> color rgb 1 }
plane { y, 0 pigment { color rgb 1 } }
background { color rgb 1 }
box { <-2.5, 0.1, -0.5>, <-0.5, 1.9, 1.5> pigment { color rgbf 1 } interior { ior 1.2 fade_distance 1 fade_power 2 fade_color <0, 0.5, 1> } }
sphere { <1.5, 1, 0.5>, 0.9 pigment { color rgbt 1 } interior { fade_distance 0.7 fade_power 1001 fade_color <1, 0.4, 0.1> } }
