#version 3.7;
#declare V = vnormalize(<0,0,0>);
#debug vstr(3, V, ",", 0, 0)
#debug "\n"
