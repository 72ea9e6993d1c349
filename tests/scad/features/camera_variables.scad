// $vpr, $vpt, $vpd, $vpf set in the file turn off the automatic view (a warning), and are checked.
$vpr = [10, 20, 30];
$vpd = "far";
cube(1);
