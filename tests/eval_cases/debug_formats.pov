// oracle: povray
#version 3.7;
#debug "no newline"
#debug " then newline\n"
#debug concat("a", "b")
#debug "\n"
