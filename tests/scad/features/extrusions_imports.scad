// Extrusions and file references as the .csg writes them.
linear_extrude(10) square(1);
linear_extrude(height = 5, twist = 90, slices = 20, scale = [2, 1], center = true) circle(1);
linear_extrude(height = -1, scale = -2, convexity = 0) square(1);
rotate_extrude(angle = 400, convexity = -1) translate([2, 0]) circle(1);
rotate_extrude(angle = 90, $fn = 7) translate([2, 0]) square(1);
import("no_such_file.stl");
surface(file = "no_such_file.dat", center = true);
projection(cut = true) cube(1);
offset(r = 1) square(1);
offset(delta = 1, chamfer = true) square(1);
offset(delta = 2) square(1);
resize([1, 2, 0], auto = [true, false]) cube(1);
resize(newsize = [3, 0, 0], auto = true) cube(1);
minkowski() { cube(1); sphere(1); }
hull() { cube(1); translate([2, 0, 0]) cube(1); }
render(convexity = 3) cube(1);
color("red") cube(1);
color([0.1, 0.2, 0.3], 0.5) cube(1);
color("#336699") cube(1);
color("nosuch") cube(1);
color([2, -1]) cube(1);
text("Hello", size = 5);
text("שלום");
text("مرحبا", direction = "ttb", script = "latin", font = "Liberation Sans:style=Bold");
group() { cube(1); }
union() cube(1);
intersection_for(i = [0:2]) rotate(i * 30) cube(2);
