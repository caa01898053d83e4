// oracle: povray
#version 3.7;
#declare S = "abc";
#declare S = concat(S, S);
#debug concat(S, " ", str(strlen(S),0,0), "\n")
