// String and list builtins: str, chr, ord, search, lookup, concat, version, is_*.
echo(str("a", 1, true), chr(65), chr([72, 105]), chr([0:3]), chr(233), ord("é"), ord(""), ord(5), ord("ab", 1));
echo(concat([1, 2], [3], 4, "s", [[5]]), concat());
echo(lookup(0.5, [[0, 0], [1, 10]]), lookup(-1, [[0, 0], [1, 10]]), lookup(5, [[0, 0], [1, 10]]), lookup("x", [[0, 0]]));
echo(search("a", "banana"), search("an", "banana", 0), search(3, [1, 3, 5, 3]), search([3, 5], [1, 3, 5, 3], 0));
echo(search("x", ["ax", "bx"]), search("b", [["a", 1], ["b", 2]]), search([9], [1, 2]), search("q", [[1, 2]], 1, 3));
echo(version(), version_num(), version_num([1, 2, 3]));
echo(is_undef(undef), is_undef(nope), is_list([]), is_num(1), is_num(0/0), is_bool(true), is_string(""), is_function(function(x) x));
f = function(x, y = 2) x * y;
echo(f(3), f, is_function(f), (function(a) a + 1)(1));
echo(f(3)(4));
