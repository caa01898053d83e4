// oracle: povray
#version 3.7;
#debug "tab[\t] quote[\"] backslash[\\]\n"
