// let in expressions and as a module, assign (deprecated), sequential assignment rules.
echo(let(a = 1, b = a + 1) [a, b]);
echo(let(a = 1) let(a = 2) a);
echo(let(a = 1, a = 2) a);
echo(let(1) 5);
let(a = 3, b = a * 2) echo(a, b);
assign(a = 1, b = 2) echo(a, b);
assign(a = 1, b = a) echo(b);
function f(x) = let(y = x * 2) let(z = y + 1) z;
echo(f(3));
