// Scene blocks declared and reused: textures, pigments, finishes, objects, transforms, cameras.
#declare T = transform { translate <1, 2, 3> rotate y*90 }
#declare P = pigment { checker rgb 1, rgb 0 scale 0.5 }
#declare F = finish { phong 1 phong_size 60 }
#declare Tex = texture { pigment { P } finish { F } }
#declare Layered = texture { Tex } texture { pigment { rgbt <1, 0, 0, 0.5> } }
#declare S = sphere { 0, 1 texture { Layered } transform T }
#declare U = union { object { S } object { S translate x } light_source { <0, 5, 0> rgb 1 } }
#declare Cam = camera { location <0, 1, -5> look_at 0 }
#declare Mat = material { texture { Tex } interior { ior 1.5 } }
#declare V = vrotate(<1, 2, 3>, y*90);
#debug concat(vstr(3, V, ",", 0, 3), "\n")
object { U }
object { S material { Mat } }
camera { Cam rotate y*10 }
light_source { <10, 10, -10> color rgb 1 }
