// Arguments: positional, named, defaults, and OpenSCAD's warnings for the rest.
module m(a, b = 2) echo(a = a, b = b);
m(1);
m(1, 2, 3);
m(b = 5, a = 4);
m(1, c = 3);
m(1, a = 2);
function f(x, y = 10) = x + y;
echo(f(1), f(1, 2), f(y = 1, x = 2), f(1, z = 3));
cube(size = 2, center = true, foo = 1);
sphere(1, 2);
echo(sin(x = 30), max(1, 2, 3), max([1, 5, 2]), min(), max("a"));
