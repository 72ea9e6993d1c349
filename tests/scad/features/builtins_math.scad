// Numeric builtins, with OpenSCAD's degree-exact trigonometry.
echo(sin(30), sin(45), sin(60), sin(90), sin(180), sin(270), sin(-30), sin(390), sin(1e300));
echo(cos(30), cos(45), cos(60), cos(90), cos(120), cos(-60), tan(30), tan(45), tan(60), tan(90), tan(135), tan(180));
echo(asin(0.5), acos(0.5), atan(1), atan2(1, 1), atan2(-1, 0), asin(0.3), acos(2));
echo(abs(-3), sign(-2), sign(0), round(2.5), round(-2.5), ceil(1.1), floor(-1.1), sqrt(2), exp(1), ln(10), log(100), log(2, 8));
echo(pow(2, 0.5), pow(-8, 1/3), min(3, 1, 2), max(3, 1, 2), min([3, "a", 1]), max([[1, 2], [1, 3]]));
echo(norm([3, 4]), norm([1, "a"]), cross([1, 0, 0], [0, 1, 0]), cross([1, 2], [3, 4]), cross([1, 0], [1, 0, 0]));
echo(sin("x"), cos(), PI, abs(1, 2));
