// OpenSCAD keeps a tail call's argument mapping and defaults from its first evaluation.
function count(n, step = 1, acc = 0) = n <= 0 ? acc : count(n - step, acc = acc + 1);
echo(count(10), count(10, 2), count(9, 3));
function g(n, b = n * 10) = n == 0 ? b : g(n - 1);
echo(g(3), g(5));
