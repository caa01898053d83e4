// Several syntax errors in one file: each is reported, parsing goes on at the next statement.
#version 3.7;
#declare A = 1 +;
sphere { <0,0,0>, 1 pigment { color rgb <1,0,0> } }
#declare B = <1,2,;
box { 0, 1 )
#if (1)
  #declare C = 3 *;
#end
camera { location <0,0,-5> look_at 0 }
#declare D = "never closed;
