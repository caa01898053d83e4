// oracle: povray
#version 3.7;
/* outer /* inner */ still comment */
#debug "after comment\n" // line comment
