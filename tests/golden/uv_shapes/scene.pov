// The uv coordinates POV-Ray 3.7 gives each shape, shown with a uv-mapped image (object-,
// texture- and pigment-level uv_mapping): sphere, box, cylinder, cone, torus, and the
// world-x/y default of disc and plane.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2, -9> look_at <0, 0.2, 0> angle 50 right x*4/3 }
light_source { <-5, 8, -10> rgb 1 }
#declare Img = pigment { image_map { png "../../images/rgb8.png" } };
#declare F = finish { ambient 0.4 diffuse 0.6 };
sphere { 0, 1 uv_mapping pigment { Img } finish { F } rotate <20, 40, 0> translate <-3, 1.5, 0> }
box { -1, 1 texture { uv_mapping pigment { Img } finish { F } } rotate <30, -35, 0> translate <0, 1.5, 0> }
cylinder { -y, y, 0.8 pigment { uv_mapping Img } finish { F } rotate <-30, 0, 20> translate <3, 1.5, 0> }
cone { -y, 1, y, 0.3 uv_mapping pigment { Img } finish { F } rotate <-40, 30, 0> translate <-3, -1.2, 0> }
torus { 0.8, 0.35 uv_mapping pigment { Img scale <0.5, 1, 1> } finish { F } rotate <-50, 20, 0> translate <0, -1.2, 0> }
disc { 0, <0.2, 0.3, -1>, 1 uv_mapping pigment { Img } finish { F } translate <3, -1.2, 0> }
plane { z, 3 uv_mapping pigment { Img scale 2 } finish { F } }
