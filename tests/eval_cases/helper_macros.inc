// Helper for the include cases: a macro defined in an included file.
#macro Helper_Triple(A) (3*A) #end
