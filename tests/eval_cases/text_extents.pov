#version 3.7;
// The boxes of text objects (layout, kerning, offsets, the 0.001° turn, glyph boxes) as POV-Ray
// computes them.
#macro Show(Name, O)
  #local A = min_extent(O);
  #local B = max_extent(O);
  #debug concat(Name, " ", vstr(3, A, ",", 0, 4), " ", vstr(3, B, ",", 0, 4), "\n")
#end
Show("timrom", text { ttf "timrom.ttf" "AVATo Wa" 0.5, 0 })
Show("cyrvetic", text { ttf "cyrvetic" "AV To" 1, <0.1, -0.2, 3> })
Show("crystal", text { ttf "crystal.ttf" "g Q" 0.25, 0 scale 2 })
Show("internal", text { internal 2 "Hi!" 0.1, 0 rotate 30*z })
Show("space", text { ttf "timrom.ttf" " x " 1, 0 })
#declare T = text { ttf "timrom.ttf" "O" 1, 0 }
#debug concat(str(inside(T, <0.05, 0.35, 0.5>), 0, 0), str(inside(T, <0.35, 0.35, 0.5>), 0, 0), str(inside(T, <0.05, 0.35, 1.5>), 0, 0), "\n")
