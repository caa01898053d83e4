#version 3.7;
poly { 1, <1, 2, 3, 4> }
