// An object pattern's colours go inside its braces (POV-Ray stops with "No matching }" here).
#version 3.7;
sphere { 0, 1 pigment { object { sphere { 0, 0.5 } } color rgb 1 color rgb 0 } }
