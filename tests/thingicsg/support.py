"""What the thingicsg runner's tests share: the paths ctest passes, the runner's modules, and a
main() that reports a suite whose every test skipped as skipped to ctest (exit 77)."""

import argparse
import subprocess
import sys
import unittest
from pathlib import Path

SOURCE = Path(__file__).resolve().parents[2]
RUNNER = SOURCE / "thingicsg" / "run"
EXPECTED = SOURCE / "thingicsg" / "expected.json"
sys.path.insert(0, str(SOURCE / "thingicsg"))

# Filled by main() from the command line.
paths = argparse.Namespace(corpus=str(SOURCE.parent / "shared" / "thingicsg"), csgeval=None, meshdiff=None,
                           baseline=None, screenshot=None)


def corpus():
    """The corpus folder, or skips the test."""
    c = Path(paths.corpus)
    if not (c / "manifest.json").exists():
        raise unittest.SkipTest(f"no ThingiCSG corpus at {c}")
    return c


def tools():
    if not (paths.csgeval and Path(paths.csgeval).exists() and paths.meshdiff and Path(paths.meshdiff).exists()):
        raise unittest.SkipTest("csgeval and meshdiff are not built (pass --csgeval and --meshdiff)")
    return ["--csgeval", paths.csgeval, "--meshdiff", paths.meshdiff]


def run_runner(*args, **kwargs):
    """thingicsg/run as a program; its CompletedProcess (text output)."""
    return subprocess.run([sys.executable, str(RUNNER), *map(str, args)], capture_output=True, text=True, **kwargs)


def main():
    ap = argparse.ArgumentParser()
    for name in vars(paths):
        ap.add_argument("--" + name, default=getattr(paths, name))
    known, rest = ap.parse_known_args()
    vars(paths).update(vars(known))
    program = unittest.main(module="__main__", argv=[sys.argv[0], *rest], exit=False, verbosity=2)
    result = program.result
    if not result.wasSuccessful():
        sys.exit(1)
    if result.testsRun and len(result.skipped) == result.testsRun:
        sys.exit(77)
    sys.exit(0)

