// A library for use <>: its functions and modules are visible, its own code and variables are not.
lib_constant = 42;
function lib_f(x) = x + lib_constant;
module lib_m() { echo(from_lib = lib_constant, fn = $fn); cube(lib_constant); }
echo("used file top level: never shown");
cube(100);
