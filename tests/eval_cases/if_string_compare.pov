// oracle: povray
#version 3.7;
#declare S = "abc";
#if (S = "abc") #debug "equal\n" #end
#if (S != "abd") #debug "differ\n" #end
#if ("a" < "b") #debug "a<b\n" #end
#if ("b" <= "a") #debug "wrong\n" #else #debug "b>a\n" #end
