// A file for include <>: textual inclusion, its code runs where it is included.
inc_constant = 7;
function inc_f(x) = x * inc_constant;
echo("included file top level");
cube(inc_constant);
