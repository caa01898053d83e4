// oracle: povray
#version 3.7;
#debug concat(str(sinh(1),0,6), " ", str(cosh(1),0,6), " ", str(tanh(0.5),0,6), " ", str(asinh(1),0,6), " ", str(acosh(2),0,6), " ", str(atanh(0.5),0,6), "\n")
