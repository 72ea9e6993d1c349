use <lib.scad>
w = 10;  // [5:30]
label = "A";
flat = false;
echo(label = label, w = w);
if (flat) {
  projection() plate(w, 5, 2);
} else {
  plate(w, 5, 2);
  if (label == "B") translate([0, 0, 2]) cube(1);
  import("part.stl");
}
