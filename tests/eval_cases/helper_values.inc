// Helper for the include cases.
#declare Helper_A = 5;
#declare Helper_V = <1, 2, 3>;
#local Helper_Local = 1;
