// $-variables are dynamically scoped: a callee sees its caller's, not its definer's.
$fn = 10;
function get_fn() = $fn;
module show() { echo(fn = $fn, fa = $fa, get = get_fn()); sphere(1); }
show();
show($fn = 20);
module outer() { $fn = 30; show(); children(); }
outer() show();
outer($fn = 40) { show(); }
translate([1, 0, 0]) { $fn = 5; sphere(1); }
translate([1, 0, 0], $fn = 6) sphere(1);
module level() { echo($parent_modules, parent_module(0), parent_module(1)); }
module wrap() level();
wrap();
echo($t, $preview, $vpd, $vpt, $vpr, $children);
x = let($z = 5) [$z];
echo(x, $z);
function f($q) = g();
function g() = $q;
echo(f(7));
