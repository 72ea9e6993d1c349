// -D assignments: parsed after the file, replacing its values in place without warnings.
size = 1;
label = "file";
echo(size, label, extra);
cube(size);
