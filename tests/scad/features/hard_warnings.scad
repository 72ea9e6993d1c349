// --hardwarnings: the first warning stops the evaluation.
echo("before");
x = undefined_name;
echo("after");
cube(1);
