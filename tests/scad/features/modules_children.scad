// User modules, children() in every form, $children, child() (deprecated).
module count() { echo(children = $children); }
count();
count() { cube(1); sphere(1); }
module pick(i) children(i);
pick(1) { cube(1); sphere(2); cylinder(1); }
pick([0, 2]) { cube(1); sphere(2); cylinder(1); }
pick([0:1]) { cube(1); sphere(2); cylinder(1); }
pick(5) { cube(1); }
pick(-1) { cube(1); }
pick("x") { cube(1); }
module all() children();
all() { cube(3); if (true) sphere(3); }
module old() child(0);
old() cube(4);
module nest() { module inner() cube(5); inner(); }
nest();
module defaults(a = 1, b = a * 2) echo(a, b);
defaults();
defaults(5);
defaults(b = 3);
children();
