#version 3.7;
#include "helper_cycle.inc"
