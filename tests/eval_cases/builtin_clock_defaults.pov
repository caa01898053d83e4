// oracle: povray
#version 3.7;
#debug concat(str(clock,0,3), " ", str(clock_delta,0,3), " ", str(clock_on,0,0), " ", str(frame_number,0,0), " ", str(initial_frame,0,0), " ", str(final_frame,0,0), " ", str(initial_clock,0,3), " ", str(final_clock,0,3), "\n")
