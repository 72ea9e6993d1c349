// Customizer parameter sets (-p FILE -P SET): values of the right type replace the defaults.
width = 10; // [5:50]
name = "default";
flag = true;
point = [1, 2, 3];
count = 7;
steps = [0:1:3];
echo(width, name, flag, point, count, steps);
cube(width);
