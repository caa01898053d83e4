// Gradient stripes with every wave form, frequency and phase.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.5, 0> right x * 4/3 }
light_source { <-4, 6, -5> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }

#declare M = color_map { [0 rgb <0.1,0.1,0.6>] [0.3 rgb <0.9,0.9,0.2>] [1 rgb <0.8,0.1,0.1>] }
box { <-2.5, -0.3, 0>, <2.5, 0.15, 0.1> pigment { gradient x color_map { M } ramp_wave scale 0.8 } finish { ambient 1 diffuse 0 } }
box { <-2.5, 0.2, 0>, <2.5, 0.65, 0.1> pigment { gradient x color_map { M } triangle_wave frequency 2 scale 0.8 } finish { ambient 1 diffuse 0 } }
box { <-2.5, 0.7, 0>, <2.5, 1.15, 0.1> pigment { gradient x color_map { M } sine_wave phase 0.3 scale 0.8 } finish { ambient 1 diffuse 0 } }
box { <-2.5, 1.2, 0>, <2.5, 1.65, 0.1> pigment { gradient x color_map { M } scallop_wave scale 0.8 } finish { ambient 1 diffuse 0 } }
box { <-2.5, 1.7, 0>, <2.5, 2.15, 0.1> pigment { gradient x color_map { M } cubic_wave scale 0.8 } finish { ambient 1 diffuse 0 } }
box { <-2.5, 2.2, 0>, <2.5, 2.65, 0.1> pigment { gradient x color_map { M } poly_wave 3 scale 0.8 } finish { ambient 1 diffuse 0 } }
