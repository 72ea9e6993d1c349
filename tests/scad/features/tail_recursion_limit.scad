// A tail call that never ends: OpenSCAD stops it after 1000000 iterations.
function forever(n) = forever(n + 1);
echo(forever(0));
