#version 3.7;
// order 2 has 10 terms
poly { 2, <1, 0, 0, 0, 1, 0, 0, 1, 0> }
