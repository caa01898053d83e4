// oracle: povray
#version 3.7;
#include "helper_macros.inc"
#debug concat(str(Helper_Triple(4),0,0), "\n")
