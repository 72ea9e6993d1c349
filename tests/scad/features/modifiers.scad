// Modifiers: % and # stay in the tree, * removes a statement, ! makes the tree its subtree.
%cube(1);
#sphere(1);
*cylinder(1);
translate([5, 0, 0]) {
  !rotate(45) cube(2);
  %cube(3);
}
!cube(9);
