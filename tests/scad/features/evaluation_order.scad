// OpenSCAD evaluates a call's named arguments in its hash map's order, and a binary operator's
// right operand before its left one; echo() shows the order.
module m(a, b, c, d) echo(a, b, c, d);
m(a = echo("a") 1, b = echo("b") 2, c = echo("c") 3, d = echo("d") 4);
cube(size = echo("size") 1, center = echo("center") true);
x = (echo("left") 1) + (echo("right") 2);
y = [10, 20][echo("index") 1];
function f(p, q) = p + q;
z = f(q = echo("q") 1, p = echo("p") 2);
module n(u, v) { $fn = 9; echo(u, v); }
n(u = $fn, v = $fn, $fn = 7);
