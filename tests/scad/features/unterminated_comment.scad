echo("a");
/* no end
cube(1);
