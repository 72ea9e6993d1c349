echo("a");
x = "no end;
cube(1);
