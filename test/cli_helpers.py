"""The command line's entry, :func:`tlp_tether_sim.cli.main`, called in the test's own process.

A ``python -m tlp_tether_sim ...`` process costs 1-3.5 CPU s of interpreter and imports before
the command does anything (measured warm: ``modes`` refusing an option 1.2, ``sweep`` refusing
a value 2.2, ``plot`` refusing a file 3.7, ``simulate --duration 1`` 3.5); a test that checks
what a command refuses or writes, not the process itself, calls the same entry here (each
command keeps one test that starts it whole). What differs from a process, and how it
is kept equivalent:

- stdout and stderr: redirected to strings for the call; every warning the command raises
  under a plain Python's filters is appended to stderr as Python prints it (so a one-line
  check still sees it);
- argparse's ``SystemExit`` (a bad option, exit 2) is returned as the exit code;
- the environment and the working folder: set for the call, restored after;
- time: a process's timeout (``timeout``) becomes a real-time alarm whose handler raises
  ``TimeoutError`` in the command (the entry reports it as an internal error, exit 1), so a
  refusal that regressed into hours of runs fails instead of hanging the suite; only a
  failing test waits it out;
- memory: the address-space cap of a process (``cap_bytes``) becomes a soft ``RLIMIT_AS``
  of this process's current size plus ``cap_bytes``, lowered for the call and raised back
  after (an unprivileged process may raise a soft limit up to its hard one), so an input that
  would eat the machine still fails here.
"""

from __future__ import annotations

import contextlib
import io
import os
import resource
import signal
import subprocess
import warnings
from collections.abc import Mapping
from pathlib import Path


def _address_space() -> int:
    """This process's virtual size [bytes] (``VmSize`` of /proc/self/status)."""
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmSize:"):
            return int(line.split()[1]) * 1024
    raise RuntimeError("no VmSize in /proc/self/status")


@contextlib.contextmanager
def _capped(cap_bytes: int | None):
    if cap_bytes is None:
        yield
        return
    soft, hard = resource.getrlimit(resource.RLIMIT_AS)
    limit = _address_space() + cap_bytes
    if hard != resource.RLIM_INFINITY:
        limit = min(limit, hard)
    resource.setrlimit(resource.RLIMIT_AS, (limit, hard))
    try:
        yield
    finally:
        resource.setrlimit(resource.RLIMIT_AS, (soft, hard))


@contextlib.contextmanager
def _time_limit(seconds: float | None):
    if seconds is None:
        yield
        return

    def expired(signum, frame):
        raise TimeoutError(f"the command ran past its limit of {seconds} s")

    previous = signal.signal(signal.SIGALRM, expired)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


@contextlib.contextmanager
def _environment(env: Mapping[str, str] | None, cwd: Path | str | None):
    saved = {k: os.environ.get(k) for k in env or {}}
    here = os.getcwd()
    os.environ.update(env or {})
    try:
        if cwd is not None:
            os.chdir(cwd)
        yield
    finally:
        os.chdir(here)
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


def _python_default_filters() -> None:
    """The warning filters of a plain ``python`` (what a user's process shows), not pytest's."""
    warnings.resetwarnings()
    warnings.simplefilter("default")
    for category in (DeprecationWarning, PendingDeprecationWarning, ImportWarning,
                     ResourceWarning):
        warnings.filterwarnings("ignore", category=category)


def cli(*args, env: Mapping[str, str] | None = None, cwd: Path | str | None = None,
        cap_bytes: int | None = None, timeout: float | None = None
        ) -> subprocess.CompletedProcess:
    """``python -m tlp_tether_sim ARGS`` through its entry in this process.

    Parameters
    ----------
    *args
        The command line (each converted with ``str``).
    env
        Variables set for the call (the rest of the environment as it is).
    cwd
        Working folder for the call.
    cap_bytes
        Address space the call may add to this process [bytes]; None: no cap.
    timeout
        Wall-time limit of the call [s] (only a failing call waits it out); None: none.

    Returns
    -------
    subprocess.CompletedProcess
        ``returncode`` (the entry's, or argparse's exit), ``stdout``, ``stderr`` (with the
        warnings raised), as :func:`subprocess.run` with ``text=True`` gives them.
    """
    from tlp_tether_sim.cli import main

    argv = [str(a) for a in args]
    out, err = io.StringIO(), io.StringIO()
    with (_environment(env, cwd), warnings.catch_warnings(record=True) as caught,
          contextlib.redirect_stdout(out), contextlib.redirect_stderr(err)):
        _python_default_filters()
        try:
            with _time_limit(timeout), _capped(cap_bytes):
                code = main(argv)
        except SystemExit as exit_:  # argparse: a bad option, or --help
            code = exit_.code if isinstance(exit_.code, int) else (0 if exit_.code is None
                                                                     else 1)
    text = err.getvalue() + "".join(warnings.formatwarning(w.message, w.category, w.filename,
                                                           w.lineno) for w in caught)
    return subprocess.CompletedProcess(["tlp_tether_sim", *argv], code, out.getvalue(), text)
