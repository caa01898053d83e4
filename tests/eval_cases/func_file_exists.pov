// oracle: povray
#version 3.7;
#debug concat(str(file_exists("helper_values.inc"),0,0), " ", str(file_exists("no_such_file.xyz"),0,0), "\n")
