// Helper for err_in_included_file: an error on line 3.
#declare Fine = 1;
#declare X = Undeclared_In_Include * 2;
