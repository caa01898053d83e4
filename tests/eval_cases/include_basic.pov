// oracle: povray
#version 3.7;
#include "helper_values.inc"
#debug concat(str(Helper_A,0,0), " ", vstr(3,Helper_V,",",0,6), "\n")
