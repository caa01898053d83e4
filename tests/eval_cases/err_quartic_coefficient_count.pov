#version 3.7;
// A quartic has 35 coefficients; this one has 34.
quartic { <1, 0, 0, 0, 2, 0, 0, 2, 0, -1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 2, 0, 1, 0, 0, 0, 0, 1, 0, -1, 0> }
