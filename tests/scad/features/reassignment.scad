// Hoisting: a variable assigned twice takes its last value in its first place.
a = 1;
echo(a);
a = 2;
module m() { b = 1; echo(b); b = 3; }
m();
include <lib/reassigns.scad>
