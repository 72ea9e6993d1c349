// Ranges too long for a loop: warnings, not hangs.
for (i = [0:1e9]) cube(i);
x = [for (i = [0:1e7]) i];
echo(len(x));
y = [each [0:1:2e6]];
echo(len(y));
module kids() children([0:20000]);
kids() cube(1);
echo([0:1e10]);
for (i = [0:0.5:1e4]) cube(i);
