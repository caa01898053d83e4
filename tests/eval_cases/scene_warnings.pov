// Warnings POV-Ray also gives: a light without a colour, a zero scale, an unclosed polygon,
// two cameras, a second assumed_gamma.
global_settings { assumed_gamma 1.0 }
global_settings { assumed_gamma 2.2 }
light_source { <0, 10, 0> }
sphere { 0, 1 scale <1, 0, 1> }
polygon { 3, <0, 0>, <1, 0>, <0, 1> }
camera { location <0, 0, -5> }
camera { location <0, 0, -6> }
