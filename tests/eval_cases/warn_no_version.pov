// No #version and no assumed_gamma: POV-Ray warns that the scene is read as a
// 3.62 scene, with gamma correction off.
sphere { 0, 1 }
