// use <> versus include <>.
use <lib/used.scad>
include <lib/included.scad>
echo(lib_f(1), inc_f(2), inc_constant, lib_constant);
$fn = 12;
lib_m();
use <lib/missing.scad>
include <lib/missing_too.scad>
