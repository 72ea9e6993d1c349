// Primitives' arguments, defaults and warnings.
cube();
cube(2);
cube([1, 2, 3], center = true);
cube("x");
cube([1, "a", 3]);
sphere(d = 4, $fn = 8);
sphere(r = 1, d = 6);
cylinder(h = 2, r1 = 1, r2 = 0.5, center = true);
cylinder(h = 2, r = 1, r1 = 3);
cylinder(d1 = 2, d2 = 4, h = 1, $fs = 0.001, $fa = 0.001);
square([2, 3]);
circle(d = 3);
polygon([[0, 0], [1, 0], [0, 1]]);
polygon(points = [[0, 0], [2, 0], [0, 2], [0.5, 0.5]], paths = [[0, 1, 2], [3]], convexity = 3);
polyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], faces = [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]]);
polyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0]], triangles = [[0, 1, 2]]);
cube(1) sphere(1);
