// oracle: povray
#version 3.7;
#debug concat(str(select(-1, 1, 2),0,0), " ", str(select(0, 1, 2),0,0), " ", str(select(1, 1, 2),0,0), " ", str(select(-1, 1, 2, 3),0,0), " ", str(select(0, 1, 2, 3),0,0), " ", str(select(1, 1, 2, 3),0,0), "\n")
