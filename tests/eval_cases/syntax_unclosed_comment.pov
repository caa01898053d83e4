#version 3.7;
sphere { 0, 1 }
/* a comment /* nested */ that never ends
