// oracle: povray
#version 3.7;
#include "helper_values"
#debug concat(str(Helper_A,0,0), "\n")
