// oracle: povray
#version 3.7;
#declare Count = 0;
#include "helper_counter.inc"
#include "helper_counter.inc"
#debug concat(str(Count,0,0), "\n")
