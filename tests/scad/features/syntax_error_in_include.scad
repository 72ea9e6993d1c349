a = 1;
include <lib/broken.scad>
echo(a);
