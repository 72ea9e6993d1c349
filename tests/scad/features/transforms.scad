// Transformations as full matrices (the .csg keeps 6 digits; csgeval keeps them all).
rotate(30) cube(1);
rotate([30, 45, 60]) cube(1);
rotate([10, undef, 20]) cube(1);
rotate(a = 45, v = [1, 1, 0]) cube(1);
rotate(a = [1, 2], v = [1, 0, 0]) cube(1);
rotate(a = "x") cube(1);
translate([1, 2]) cube(1);
translate(1 / 3) cube(1);
scale(2) cube(1);
scale([2, 3]) cube(1);
mirror([1, 1, 0]) cube(1);
mirror() cube(1);
multmatrix([[1, 0, 0, 5], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 2]]) cube(1);
multmatrix([[2, 1]]) cube(1);
translate([1, 0, 0]) { a = 2; cube(a); }
