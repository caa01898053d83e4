// Objects in a CSG must come before its modifiers.
union {
  sphere { 0, 1 }
  translate x
  sphere { x, 1 }
}
