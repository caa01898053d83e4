// oracle: povray
#version 3.7;
#declare Sq = function(a) { a*a }
#declare SumSq = function(a, b) { Sq(a) + Sq(b) }
#debug concat(str(SumSq(3,4),0,0), "\n")
