"""The processes a model's task starts (csgeval, meshdiff, openscad, Xvfb) die with it: a Dask
worker killed mid-model must not leave them running on its machine (Linux prctl
PR_SET_PDEATHSIG; elsewhere they are merely not tied to it)."""

import ctypes
import os
import signal
import subprocess

PR_SET_PDEATHSIG = 1
try:
    # Looked up now: the hook below runs between fork and exec, where nothing may be loaded.
    _prctl = ctypes.CDLL(None, use_errno=True).prctl
except (OSError, AttributeError):
    _prctl = None


def die_with_parent():
    """A Popen preexec_fn: SIGKILL this child when the thread that started it ends."""
    if _prctl is not None:
        _prctl(PR_SET_PDEATHSIG, signal.SIGKILL)


def popen(cmd, **kwargs):
    """subprocess.Popen in its own session (a timeout kills the whole group), tied to its parent."""
    return subprocess.Popen(cmd, start_new_session=True, preexec_fn=die_with_parent, **kwargs)


def run(cmd, timeout, **kwargs):
    """subprocess.run through popen(): the group is killed on a timeout (TimeoutExpired raised)."""
    if kwargs.pop("capture_output", False):
        kwargs.update(stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    proc = popen(cmd, **kwargs)
    try:
        out, err = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.communicate()
        raise
    return subprocess.CompletedProcess(cmd, proc.returncode, out, err)
