// oracle: povray
#version 3.7;
#declare I = 0;
#while (I < 3)
  #switch (I)
  #case (1) #debug "one\n" #break
  #else #debug "other\n"
  #end
  #declare I = I + 1;
#end
