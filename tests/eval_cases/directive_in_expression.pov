// oracle: povray
// Conditional directives where an operand stands, and `;` inside the branch of a #declare.
#version 3.7;
#declare Q = 1;
#declare V = #if (Q) 2; #else 3; #end
#debug concat(str(V, 0, 0), "\n")
#declare W = <1, #if (Q) 2 #else 3 #end, 4>;
#debug concat(vstr(3, W, ",", 0, 0), "\n")
#declare W = <1, #if (!Q) 2 #else 3 #end, 4>;
#debug concat(vstr(3, W, ",", 0, 0), "\n")
#declare S = 2;
#declare U = <#switch (S) #case (1) 10 #break #case (2) 20 #break #end, 0>;
#debug concat(vstr(2, U, ",", 0, 0), "\n")
#declare X = max(1, #ifdef (Q) 5 #else 0 #end);
#debug concat(str(X, 0, 0), "\n")
