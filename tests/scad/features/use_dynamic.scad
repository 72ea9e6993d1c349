// Calls into a used library: its own $-variables, the caller's, and its assignments' side effects.
use <lib/used_dynamic.scad>
$fn = 5;
lm();
echo(lf());
echo(lf($fa = 3));
translate([0, 0, 0]) { $fn = 7; $fa = 4; lm(); }
