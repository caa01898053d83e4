// An animation: the ball moves with the clock; frame_number and clock_delta are checked.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> angle 50 right x*4/3 }
light_source { <-5, 10, -8> color rgb 1 }
plane { y, 0 pigment { checker } }
sphere { <-2 + 4*clock, 1, 0>, 0.7 pigment { color rgb <1, 0.4, 0.1> } }
#debug concat("frame ", str(frame_number, 0, 0), " clock ", str(clock, 0, 3), " delta ", str(clock_delta, 0, 3), "\n")
