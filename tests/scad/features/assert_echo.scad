// assert and echo as modules and in expressions; a failed assertion stops everything.
echo("plain", x = 1, [1, "a"]);
echo();
echo("100%", "a%1$sb", "%");
v = echo("in expression") 5;
w = assert(v == 5) v + 1;
echo(v, w);
assert(true) cube(1);
module checked(n) { assert(n > 0, str("n must be positive, not ", n)); cube(n); }
checked(2);
checked(-1);
