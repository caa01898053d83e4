// oracle: povray
#version 3.7;
#debug concat(str(exp(1),0,10), " ", str(log(100),0,6), " ", str(ln(exp(2)),0,6), " ", str(log(2),0,10), "\n")
