// A warning repeated more than five times in a row is shown five times (echo lines between
// do not break the run).
for (i = [0:9]) { echo(i); cube(size = undefined_name); }
for (i = [0:3]) cube(nope1);
for (i = [0:3]) cube(nope2);
