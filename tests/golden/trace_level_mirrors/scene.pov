// Two facing mirrors: max_trace_level ends the recursion in black; adc_bailout stops weak rays.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
global_settings { max_trace_level 6 adc_bailout 0.01 }
light_source { <0, 5, -4> color rgb 1 }
plane { y, 0 pigment { checker color rgb 1 color rgb 0.4 } }
box { <-2.5, 0, 1>, <2.5, 2.5, 1.1> pigment { color rgb 0.05 } finish { reflection 0.9 } }
box { <-2.5, 0, -3.1>, <2.5, 2.5, -3> pigment { color rgb 0.05 } finish { reflection 0.9 } }
sphere { <0, 0.8, 0>, 0.6 pigment { color rgb <1, 0.4, 0.1> } }
camera { location <0.3, 1.5, -2.5> look_at <0, 0.9, 1> angle 70 right x*4/3 }
