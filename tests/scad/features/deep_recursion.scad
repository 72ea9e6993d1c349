// Recursion within OpenSCAD's stack: thousands of levels are fine.
function depth(n) = n == 0 ? 0 : 1 + depth(n - 1);
echo(depth(6000));
module stack(n) { if (n > 0) stack(n - 1); }
stack(2000);
echo("done");
