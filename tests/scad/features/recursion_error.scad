// Infinite recursion: OpenSCAD's error with a trace of the calls, and an empty tree.
function down(n) = 1 + down(n + 1);
cube(1);
echo(down(0));
