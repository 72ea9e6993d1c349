// List comprehensions: for, each, if/else, C-style for, let, nesting and flattening.
echo([for (i = [0:4]) i * i]);
echo([for (i = [0:2], j = [0:1]) [i, j]]);
echo([for (i = [1, 2, 3]) if (i != 2) i]);
echo([for (i = [0:5]) if (i % 2 == 0) i else -i]);
echo([for (a = 1, b = 2; a < 20; a = a + b, b = b + 1) [a, b]]);
echo([each [1, 2], each [[3], [4]], each "ab", each [0:2], each 5, each undef]);
echo([each for (i = [0:2]) [i, i]]);
echo([for (i = [0:3]) let (s = i * 10) s + 1]);
echo([let (n = 3) for (i = [0:n]) i]);
echo([1, (for (i = [0:1]) i), 4]);
echo([for (c = "hé!") c]);
echo([for (i = 7) i], [for (i = undef) i], [for (i = [3:1]) i]);
echo([if (true) 1], [if (false) 1], [for (i = [0:1]) for (j = [0:1]) if (i == j) [i, j]]);
echo([for (i = [1:-1:3]) i], [for (i = [0:0:1]) i]);
