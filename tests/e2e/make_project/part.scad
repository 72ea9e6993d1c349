// Made into part.stl by `make` when the model imports it (-m make).
translate([0, 0, -3]) cylinder(r = 2, h = 3, $fn = 12);
