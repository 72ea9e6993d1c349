// Two different ! roots: the first wins, with a warning for the second.
!cube(1);
translate([1, 0, 0]) !sphere(1);
for (i = [0:2]) !cylinder(i);
