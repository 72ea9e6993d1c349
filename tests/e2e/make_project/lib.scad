// A library the model `use`s: its modules, not its top-level geometry.
module plate(w, d, h) { cube([w, d, h]); }
cube(100);  // not drawn by a `use`
