"""The ThingiCSG regression runner's parts (thingicsg/run is its command line): one model's task
(evaluate, judge, render, library, children), where the tasks run (dispatch), and what a run
makes of their rows (gate, report, report_html). A package, so that a Dask cluster gets it as
one zip (dispatch.py) and its names cannot clash with a worker's own modules."""

import sys

# A later run's zip reloads this package on a long-lived worker: forget the earlier run's
# modules, so that they are imported again from the new zip.
for _name in [n for n in sys.modules if n.startswith(__name__ + ".")]:
    del sys.modules[_name]
