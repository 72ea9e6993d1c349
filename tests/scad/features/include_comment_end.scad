// An included file ending in a line comment comments out the rest of the include's line.
include <lib/ends_in_comment.scad> cube(100);
echo(x);
cube(1);
