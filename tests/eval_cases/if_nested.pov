// oracle: povray
#version 3.7;
#declare A = 1; #declare B = 0;
#if (A)
  #if (B) #debug "ab\n" #else #debug "a only\n" #end
#else
  #debug "none\n"
#end
