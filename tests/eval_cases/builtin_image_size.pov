// oracle: povray
#version 3.7;
#debug concat(str(image_width,0,0), " ", str(image_height,0,0), "\n")
