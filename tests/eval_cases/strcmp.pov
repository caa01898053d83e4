// oracle: povray
#version 3.7;
#debug concat(str(strcmp("a","b"),0,0), " ", str(strcmp("b","a"),0,0), " ", str(strcmp("same","same"),0,0), "\n")
