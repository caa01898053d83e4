// A misspelt keyword inside a block: the error points at it and suggests the keyword.
sphere {
  <0, 0, 0>, 1
  tranlsate x
}
