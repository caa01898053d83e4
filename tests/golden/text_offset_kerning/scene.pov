// Thin text with a per-character offset vector (its z part is ignored, as in POV-Ray), kerned pairs
// in timrom.ttf and cyrvetic.ttf, a space, `internal` fonts and a font named without its extension.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { orthographic location <2.3, 0.3, -5> look_at <2.3, 0.3, 0> right 5.2*x up 3.9*y }
light_source { <-2, 4, -6> color rgb 1 }
background { rgb <0.1, 0.12, 0.15> }
text { ttf "timrom.ttf" "AVATo Wa" 0.02, 0 pigment { rgb 1 } translate <0, 1.1, 0> }
text { ttf "cyrvetic" "AVATo Wa" 0.02, <0.05, -0.03, 0.5> pigment { rgb <1, 0.6, 0.2> } translate <0, 0.2, 0> }
text { internal 1 "LT yV" 0.1, 0.02 pigment { rgb <0.4, 0.9, 0.4> } rotate 5*z translate <0, -0.7, 0> }
text { internal 0 "POV" 0.1, 0 pigment { rgb <0.6, 0.6, 1> } scale 0.6 translate <2.6, -0.9, 0> }
