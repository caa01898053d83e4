// image_map's map types: spherical (1), cylindrical (2, with and without once), torus (5) and
// planar (0) on a tilted plane.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1.2, -7> look_at <0, 0.4, 0> angle 50 right x*4/3 }
light_source { <-5, 8, -10> rgb 1 }
#declare Img = "../../images/rgb8.png";
#declare F = finish { ambient 0.3 diffuse 0.7 };
sphere { 0, 1
  pigment { image_map { png Img map_type 1 } rotate y*30 }
  finish { F } translate <-2.2, 1.4, 0> }
cylinder { 0, y, 1
  pigment { image_map { png Img map_type 2 } rotate y*-60 }
  finish { F } scale <0.8, 1.6, 0.8> translate <0, 0.6, 0> }
cylinder { 0, y, 1
  pigment { image_map { png Img map_type 2 once } scale <1, 0.5, 1> translate y*0.25 rotate y*200 }
  finish { F } scale <0.8, 1.6, 0.8> translate <2.3, 0.6, 0> }
torus { 1, 0.4
  pigment { image_map { png Img map_type 5 } }
  finish { F } rotate x*-50 translate <-1.6, -1.2, -1> }
plane { y, -1.6
  pigment { image_map { png Img interpolate 2 } rotate x*90 scale 1.7 }
  finish { F } }
