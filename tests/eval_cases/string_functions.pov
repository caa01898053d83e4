// oracle: povray
#version 3.7;
#debug concat(concat("a","b","c"), " ", chr(65), " ", str(asc("A"),0,0), " ", str(val("12.5"),0,2), " ", str(val("  3e2xyz"),0,0), " ", str(strlen("hello"),0,0), " ", substr("abcdef",2,3), " ", strupr("MiXeD"), " ", strlwr("MiXeD"), "\n")
