// Helper for the include cases: counts how often it was included.
#declare Count = Count + 1;
