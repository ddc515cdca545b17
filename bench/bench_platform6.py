"""Cost of the coupled platform in six degrees of freedom with its tendons in 3-D, against the
same tendons under the same top motion without the platform, and against the planar step.

    python bench/bench_platform6.py [--layout FILE] [--tendons 16] [--nodes 50] [--hs 6]
        [--duration 100] [--heading 30] [--spreading cos2s|none] [--directions 10]

The layout's hull held by ``--tendons`` of its base tendon (the benchmark as published by
default; four per spoke, 2 m apart across it, as ``bench_layout.py``), each at the excess
buoyancy shared by their count, in a JONSWAP sea of ``--hs`` (Tp = 10 s) towards
``--heading``, spread by cos-2s over ``--directions`` equal-energy bins. Cases, each in this
run:

* ``6-DOF, 3-D``: the coupled step with every tendon in 3-D (``tendon_model: spatial``), all six
  degrees of freedom; its real-time factor, cost per step and tendon-step, Newton iterations a
  tendon-step, and its breakdown: the forcing of the hull (Python, per block), the tendons
  stepped alone under the same top motion (each a Stepper, the platform's record turned into
  drive rows) and the rest, the platform's share (its solves, the condensation, the
  corrections);
* ``planar``: the same layout in a head sea with planar tendons (surge, heave, pitch).

Every cost is CPU time of this process (``time.process_time``), as ``bench_layout.py``: it
used to be wall time, which on the shared machine includes the time the ``nice``d process
waited for a core (its CPU pressure stall, /proc/pressure/cpu, runs at 75-85 %), and read
0.15-0.43 s a step for both cases alike in some runs, 0.4-1 ms in others. The wall time is
shown beside it (``wall/CPU``: 1 on an idle machine). Not a test: read the ratios of one run.
"""

from __future__ import annotations

import argparse
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_layout import coupled_layout  # noqa: E402

from tlp_tether_sim.model.layout import Layout  # noqa: E402
from tlp_tether_sim.model.coupled_platform import PLATFORM_COLUMNS, _connector_drive  # noqa: E402
from tlp_tether_sim.model.kernels import DRIVE_COLUMNS  # noqa: E402
from tlp_tether_sim.model.tendon_set import TendonSet  # noqa: E402

BLOCK = 50  # steps a call, as a real-time node's tick at most


def drives_from(tendons: TendonSet, platform: np.ndarray) -> list[np.ndarray]:
    """Each connector's drive rows from the platform's record (accelerations by differences)."""
    dt = tendons.layout.base.time_step
    xi = platform[:, 1:7]
    xid = platform[:, 7:13]
    xidd = np.gradient(xid, dt, axis=0)
    c = tendons.coupled
    out = []
    for t in tendons.layout.tendons:
        rows = np.zeros((len(platform), DRIVE_COLUMNS))
        for s in range(len(platform)):
            _connector_drive(t.x, t.y, t.connector_height, c.kinematics, xi[s], xid[s],
                             xidd[s], rows[s], c.dims == 3)
        out.append(rows)
    return out


def prescribed(layout: Layout, start: np.ndarray, drives: list[np.ndarray], steps: int) -> float:
    """CPU time [s] of the same tendons as a prescribed set (one compiled call a block, the
    sea's arrays shared) under the coupled run's connector ``drives``, from their static shapes
    under the ``start`` rows (T, DRIVE_COLUMNS)."""
    tendons = TendonSet(replace(layout, platform="prescribed", hull=None))
    for s, row in zip(tendons.steppers, start):
        s.reset(motion=row)
        s.relax()
    done = 0

    def rows(n: int) -> list[np.ndarray]:
        return [np.ascontiguousarray(d[done:done + n]) for d in drives]

    tendons.drives = rows
    start = time.process_time()
    for done in range(0, steps, BLOCK):
        tendons.advance(min(BLOCK, steps - done))
    return time.process_time() - start


def run(tendons: TendonSet, steps: int) -> tuple[float, float, float, np.ndarray]:
    """(CPU time of the blocks [s], of which the forcing [s], their wall time [s], the
    platform's record)."""
    c = tendons.coupled
    forcing = 0.0
    original = c.forcing

    def timed(t0: float, n: int) -> np.ndarray:
        nonlocal forcing
        start = time.process_time()
        out = original(t0, n)
        forcing += time.process_time() - start
        return out

    c.forcing = timed
    records = []
    start, wall = time.process_time(), time.perf_counter()
    for k in range(0, steps, BLOCK):
        records.append(tendons.advance(min(BLOCK, steps - k)).platform)
    cpu, wall = time.process_time() - start, time.perf_counter() - wall
    c.forcing = original
    return cpu, forcing, wall, np.vstack(records)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--layout", default="mit_nrel_tlp_benchmark_layout.yaml",
                        help="layout file (its base tendon and hull)")
    parser.add_argument("--tendons", type=int, default=16)
    parser.add_argument("--nodes", type=int, default=50)
    parser.add_argument("--hs", type=float, default=6.0,
                        help="significant wave height [m] (the benchmark's; at Tp = 10 s at "
                        "most 9.2 m, DNV-RP-C205's steepness)")
    parser.add_argument("--duration", type=float, default=100.0, help="simulated seconds [s]")
    parser.add_argument("--heading", type=float, default=30.0, help="wave heading [deg]")
    parser.add_argument("--spreading", default="cos2s", help="none or cos2s")
    parser.add_argument("--directions", type=int, default=10, help="directional bins")
    args = parser.parse_args()
    sea = {"nodes": args.nodes, "significant_wave_height": args.hs, "wave_heading": args.heading,
           "current_heading": args.heading}
    if args.spreading != "none":
        sea.update(spreading=args.spreading, wave_directions=args.directions)
    spatial = {**sea, "tendon_model": "spatial", "motion_source": "harmonic"}
    planar = {"nodes": args.nodes, "significant_wave_height": args.hs}
    kwargs = {"path": args.layout}
    for changes in (spatial, planar):  # load the compiled kernels, coupled and prescribed
        warm = TendonSet(coupled_layout(8, {**changes, "nodes": 10}, **kwargs))
        platform = np.vstack([warm.advance(2).platform for _ in range(3)])
        prescribed(warm.layout, warm.coupled.drive_rows(), drives_from(warm, platform), 6)
    print(f"{args.tendons} tendons, N = {args.nodes}, Hs = {args.hs:g} m, {args.duration:g} s; "
          f"3-D sea towards {args.heading:g} deg, spreading {args.spreading}")
    print(f"{'case':<12}{'RTF':>8}{'us/step':>10}{'us/tendon-step':>16}{'its/step':>10}"
          f"{'forcing':>9}{'tendons':>9}{'platform':>10}{'wall/CPU':>10}  (CPU time)")
    for name, changes in (("6-DOF, 3-D", spatial), ("planar", planar)):
        layout = coupled_layout(args.tendons, changes, **kwargs)
        tendons = TendonSet(layout)
        start = tendons.coupled.drive_rows()  # at the static position
        steps = int(round(args.duration / layout.base.time_step))
        cpu, forcing, wall, platform = run(tendons, steps)
        its = sum(s.iterations for s in tendons.steppers) / (steps * args.tendons)
        alone = prescribed(layout, start, drives_from(tendons, platform), steps)
        share = {"forcing": forcing / cpu, "tendons": alone / cpu}
        share["platform"] = 1.0 - share["forcing"] - share["tendons"]
        us = cpu / steps * 1e6
        print(f"{name:<12}{args.duration / cpu:8.0f}{us:10.1f}{us / args.tendons:16.2f}"
              f"{its:10.3f}{100 * share['forcing']:8.1f}%{100 * share['tendons']:8.1f}%"
              f"{100 * share['platform']:9.1f}%{wall / cpu:10.2f}", flush=True)
        moved = [PLATFORM_COLUMNS[1 + j] for j in range(6) if np.abs(platform[:, 1 + j]).max() > 0]
        print(f"{'':<12}platform moves in {', '.join(moved)}")


if __name__ == "__main__":
    main()
