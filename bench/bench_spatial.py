"""Cost of a tendon step in 3-D against the planar step, with its breakdown, same run.

    python bench/bench_spatial.py [--duration 600] [--rounds 3]

For the 260 m tether (Hs = 15 m, force top) and the tlp_tendon (JONSWAP Hs = 6 m, current,
axial wave load; force top, since its RAO motion is for head seas) at N = 50 and 120: the
planar step at heading 0, the 3-D model forced on the same sea (``tendon_model: spatial``) and
the 3-D model in an oblique sea (heading 30 deg, the current at -60 deg). Each case's cost per
step is the least over blocks of about a millisecond of ``advance`` in ``--rounds`` interleaved
rounds (the machine is shared: its load comes and goes; the least is the case's own cost).
Target: 3-D <= 1.6x the planar step.

The breakdown times each part of the step in a compiled loop on the state the run ended in,
times the calls a step makes (Newton iterations a step; factorisations a step): the sea's
kinematics (once a step), the residual and the solve with the kept matrix (once an iteration),
the iteration matrix and its factorisation (when refreshed), the checks and stress profile and
the record row (once a step). The rest of the measured step is the predictor, the
generalized-alpha updates and the loop. Not a test: read the ratios of one run.
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np
from numba import njit

from tlp_tether_sim.model import Stepper, kernels, load_preset
from tlp_tether_sim.model.banded import band_lu, band_solve
from tlp_tether_sim.model.stepper import RECORD_COLUMNS

CASES = (("planar, heading 0", {}),
         ("3-D forced, heading 0", {"tendon_model": "spatial"}),
         ("3-D, waves 30 deg, current -60", {"wave_heading": 30.0, "current_heading": -60.0}))
PRESETS = (("tether, Hs = 15 m", "tether", {}),
           ("tlp_tendon (force top), Hs = 6 m", "tlp_tendon", {"top_boundary": "force"}))


@njit
def _kinematics(sea, scheme, scratch, t, reps):
    for i in range(reps):
        kernels.sea_kinematics(sea, scheme, scratch, t + i * scheme.dt)


@njit
def _residual(tether, kin, q, qd, qdd, tension, out, reps):
    for _ in range(reps):
        kernels.residual(tether, kin, q, qd, qdd, tension, 0.0, 0.0, out, 0.0, 0.0)


@njit
def _solve(band, rhs, work, reps):
    for _ in range(reps):
        work[:] = rhs
        band_solve(band, work)


@njit
def _factorise(tether, kin, q, tension, band, coupling, reps):
    for _ in range(reps):
        kernels.iteration_matrix(tether, kin, q, tension, 0.5, 1e-3, 1e-4, band, coupling)
        band_lu(band)


@njit
def _checks(tether, scratch, q, reps):
    for _ in range(reps):
        kernels.check_and_profile(tether, scratch, q, 0.0)


@njit
def _record(tether, sea, scratch, q, drive, row, envelope, reps):
    for _ in range(reps):
        kernels._record_step(tether, sea, scratch, q, drive, 0.0, row, envelope)


#: Length of one timed sample [s]: short, so that many samples run without another process
#: interrupting them, and the least is the code's own cost.
SAMPLE = 1e-3


def _per_call(fn, *args, repeats: int = 60) -> float:
    """Least time of one call [us] over ``repeats`` loops of about ``SAMPLE`` each."""
    fn(*args, 2)  # compile
    t0 = time.perf_counter()
    fn(*args, 20)
    reps = max(2, int(SAMPLE / max((time.perf_counter() - t0) / 20, 1e-9)))
    best = math.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn(*args, reps)
        best = min(best, (time.perf_counter() - t0) / reps * 1e6)
    return best


def breakdown(s: Stepper) -> dict[str, float]:
    """Cost of each part of a step [us] on ``s``'s present state (see the module docstring)."""
    tether, sea, scheme = s._tether, s._sea, s._scheme
    scratch = s._scratch
    res = np.zeros_like(s.q)
    drive = s.drive
    row = np.zeros(len(RECORD_COLUMNS))
    envelope = np.zeros_like(s._envelope)  # the stepper's own shape (4, N + 1)
    kin = _per_call(_kinematics, sea, scheme, scratch, s.time)
    residual = _per_call(_residual, tether, scratch.kin, s.q, s.qd, s.qdd, s.tension, res)
    band = scratch.band.copy()
    coupling = scratch.coupling.copy()
    factor = _per_call(_factorise, tether, scratch.kin, s.q, s.tension, band, coupling)
    solve = _per_call(_solve, band, res + 1.0, res.copy())
    checks = _per_call(_checks, tether, scratch, s.q)
    record = _per_call(_record, tether, sea, scratch, s.q, drive, row, envelope)
    return {"kinematics": kin, "residual": residual, "solve": solve, "factorise": factor,
            "checks": checks, "record": record}


def run(p, duration: float) -> tuple[float, float, Stepper]:
    """(us a step, Newton iterations a step, the stepper) over ``duration`` [s]: the least
    cost a step of blocks of about ``SAMPLE`` (the stepper's own ``advance``)."""
    s = Stepper(p)
    s.advance(p.tension, steps=50)
    t0 = time.perf_counter()
    s.advance(p.tension, steps=50)
    block = max(5, int(SAMPLE / ((time.perf_counter() - t0) / 50)))
    best = math.inf
    for _ in range(max(1, int(round(duration / p.time_step)) // block)):
        t0 = time.perf_counter()
        s.advance(p.tension, steps=block)
        best = min(best, (time.perf_counter() - t0) / block)
    return best * 1e6, s.iterations / s.steps, s


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--duration", type=float, default=600.0, help="simulated seconds [s]")
    parser.add_argument("--rounds", type=int, default=3)
    args = parser.parse_args()
    parts = ("kinematics", "residual", "solve", "factorise", "checks", "record")
    for title, preset, base in PRESETS:
        width = max(len(label) for label, _ in CASES) + 2
        print(f"\n{title:<{width}}{'N':>5}{'us/step':>9}{'vs planar':>10}{'its/step':>9}"
              + "".join(f"{name:>11}" for name in parts) + f"{'rest':>8}")
        for n in (50, 120):
            params = [load_preset(preset, nodes=n, **base, **changes) for _, changes in CASES]
            for p in params:
                Stepper(p).advance(p.tension, steps=5)  # compile / load the cache
            best = [math.inf] * len(CASES)
            its = [0.0] * len(CASES)
            last = [None] * len(CASES)
            for _ in range(args.rounds):
                for k, p in enumerate(params):
                    cost, its[k], last[k] = run(p, args.duration / args.rounds)
                    best[k] = min(best[k], cost)
            for (label, _), cost, it, s in zip(CASES, best, its, last):
                b = breakdown(s)
                # factorisations a step: one in refactor_every steps by the schedule (more when
                # the tension moves or Newton is slow: those fall in "rest")
                per_step = {"kinematics": 1.0, "residual": it, "solve": it,
                            "factorise": 1.0 / s._scheme.refactor_every, "checks": 1.0,
                            "record": 1.0}
                shares = {k: b[k] * per_step[k] for k in parts}
                rest = cost - sum(shares.values())
                print(f"{label:<{width}}{n:5d}{cost:9.2f}{cost / best[0]:9.2f}x{it:9.3f}"
                      + "".join(f"{shares[k]:11.2f}" for k in parts) + f"{rest:8.2f}",
                      flush=True)
    print("\n(us a step; the parts are us a step: per call times calls a step, the "
          "factorisation at one in refactor_every steps; target: 3-D <= 1.6x planar)")


if __name__ == "__main__":
    main()
