// A used library's top-level assignments run again for every call into it, in a context of its
// own on the dynamic stack, below the callee.
$fn = 20;
noted = echo("library assignments evaluated") 1;
callers_fa = $fa;
module lm() echo(lib_fn = $fn, callers_fa = callers_fa);
function lf() = [$fn, callers_fa, noted];
