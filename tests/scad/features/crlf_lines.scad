a = 1;
// comment

echo(undefined_here);
b = "x
y";
echo(b, undefined_too);
