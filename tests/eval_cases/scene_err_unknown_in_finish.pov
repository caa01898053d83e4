// A keyword of another block inside finish, with the list of what is allowed.
sphere { 0, 1 finish { phong 1 scale 2 } }
