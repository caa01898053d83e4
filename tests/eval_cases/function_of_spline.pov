// oracle: povray
#version 3.7;
#declare F = function {
  spline {
    linear_spline
    0, <0,0,0>
    1, <2,4,6>
  }
}
#debug concat(vstr(3,F(0.5),",",0,2), " ", vstr(3,F(0.25),",",0,2), "\n")
