// Helper for err_include_cycle: includes itself without end.
#include "helper_cycle.inc"
