// A C-style for that never ends: OpenSCAD stops it after 1000000 rounds.
x = [for (i = 0; true; i = i + 1) i];
echo(len(x));
