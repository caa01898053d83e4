// oracle: povray
#version 3.7;
#declare C = array[3] {
  color rgb <0.5, 0.4, 0.3>,
  color rgb 0.8,
  rgb <1,0,0>
};
#debug concat(vstr(5,C[0],",",0,1), "\n")
#debug concat(vstr(5,C[1],",",0,1), "\n")
#debug concat(vstr(5,C[2],",",0,1), "\n")
