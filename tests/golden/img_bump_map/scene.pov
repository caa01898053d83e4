// bump_map: grey heights (raw values, no gamma), bump_size, use_index on a palette image,
// interpolation, on a plane lit from the side, and on a sphere (map_type 1).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 3, -5> look_at <0, 0, 0> angle 45 right x*4/3 }
light_source { <-8, 4, -3> rgb 1 }
#declare D = "../../images/";
plane { y, 0
  texture {
    pigment { rgb 0.8 }
    normal { bump_map { png concat(D, "grey8.png") bump_size 3 } scale 0.6 }
    finish { ambient 0.1 diffuse 0.9 } } }
box { <0.5, 0, -1.5>, <2.5, 0.3, 0.5>
  texture {
    pigment { rgb <0.6, 0.8, 1> }
    normal { bump_map { png concat(D, "palette.png") use_index interpolate 2 } bump_size 0.4 rotate x*90 scale 0.5 }
    finish { ambient 0.1 diffuse 0.9 } } }
sphere { <-1.6, 0.8, -0.5>, 0.8
  texture {
    pigment { rgb <1, 0.9, 0.7> }
    normal { bump_map { pgm concat(D, "grey.pgm") map_type 1 bump_size 2 } }
    finish { ambient 0.1 diffuse 0.9 phong 0.5 } } }
