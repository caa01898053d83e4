// oracle: povray
#version 3.7;
#declare C = rgbft <0.1,0.2,0.3,0.4,0.5>;
#debug concat(str(C.red,0,1), " ", str(C.green,0,1), " ", str(C.blue,0,1), " ", str(C.filter,0,1), " ", str(C.transmit,0,1), " ", str(C.x,0,1), " ", str(C.gray,0,4), "\n")
