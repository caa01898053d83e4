// oracle: povray
// Object patterns with their blend list inside the braces: colours, pigments, one entry (the other
// from the default map), and the default colours; read back through pigment functions.
#version 3.7;
global_settings { assumed_gamma 1 }
#declare O = sphere { <1, 0, 0>, 0.5 }
#declare A = function { pigment { object { O color rgb <1, 0, 0>, color rgb <0, 1, 0> } } }
#declare B = function { pigment { object { sphere { 0, 1 } pigment { rgb 0.25 } pigment { gradient x } } } }
#declare C = function { pigment { object { O rgb <0.5, 0.5, 0> } } }
#declare D = function { pigment { object { O } } }
#debug concat(vstr(3, A(0, 0, 0), " ", 0, 3), " / ", vstr(3, A(1, 0, 0), " ", 0, 3), "\n")
#debug concat(vstr(3, B(2.5, 0, 0), " ", 0, 3), " / ", vstr(3, B(0.75, 0, 0), " ", 0, 3), "\n")
#debug concat(vstr(3, C(0, 0, 0), " ", 0, 3), " / ", vstr(3, C(1, 0, 0), " ", 0, 3), "\n")
#debug concat(vstr(3, D(0, 0, 0), " ", 0, 3), " / ", vstr(3, D(1, 0, 0), " ", 0, 3), "\n")
