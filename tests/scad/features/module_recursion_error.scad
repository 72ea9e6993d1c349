// Infinite module recursion.
module m(n) { sphere(n); m(n + 1); }
m(1);
