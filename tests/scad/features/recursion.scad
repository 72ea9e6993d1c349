// Recursion: plain, tail calls (no depth limit), recursive modules and children.
function fact(n) = n <= 1 ? 1 : n * fact(n - 1);
function count(n, acc = 0) = n == 0 ? acc : count(n - 1, acc + 1);
function fib(n) = n < 2 ? n : fib(n - 1) + fib(n - 2);
echo(fact(10), fact(170), fact(171));
echo(count(100000));
echo([for (i = [0:15]) fib(i)]);
module tree(depth) {
  cube(depth);
  if (depth > 0) translate([0, 0, depth]) tree(depth - 1);
}
tree(4);
function tail_with_let(n) = n == 0 ? "done" : let(m = n - 1) tail_with_let(m);
echo(tail_with_let(5000));
