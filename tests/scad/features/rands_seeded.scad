// rands() with a seed gives OpenSCAD's numbers (its generator is std::mt19937).
echo(rands(0, 1, 3, 42));
echo(rands(-5, 5, 4, 0));
echo(rands(10, 20, 2, 1.5), rands(0, 100, 3, -7));
echo(rands(1, 1, 2, 3), rands(5, 0, 2, 9), rands(0, 1, -2, 4));
seeded = rands(0, 1, 1, 123);
echo(seeded, rands(0, 1, 2));
echo(rands(0, 1), rands("a", 1, 1));
