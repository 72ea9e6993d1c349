a = 1;
// comment

b = "x
y";
c = [1, 2;
