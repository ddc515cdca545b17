"""Cost of a tendon failure and of the axial law in the coupled step, against the same layout
intact, in one run.

    python bench/bench_failure.py [--layout FILE] [--duration 40] [--repeats 3]

Three cases of the same coupled layout in its shipped sea, interleaved ``repeats`` times (the
fastest of each kept): intact; armed (a failure due after the run and an overload never
reached: every step checks them, nothing breaks); and ``bow_1`` broken at the start (the
hull and seven tendons stepped, the broken one's released force); and the intact layout with
``axial_law: linear`` against the file's ``tension_only`` (no tendon slack in this sea: the
same numbers bit for bit, so the ratio is the law's own cost). Prints the cost per step and
each case's ratio to the intact one.

Not a test: read the ratios of one run (the machine may be shared).
"""

from __future__ import annotations

import argparse
import time

from tlp_tether_sim.model.failure import Failure
from tlp_tether_sim.model.layout import Layout
from tlp_tether_sim.model.tendon_set import TendonSet


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--layout", default="mit_nrel_tlp_benchmark_layout.yaml")
    parser.add_argument("--duration", type=float, default=40.0, help="simulated seconds [s]")
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    layout = Layout.load(args.layout)
    steps = int(round(args.duration / layout.base.time_step))
    cases = {"intact": (), "armed": (Failure("bow_1", time=1e6), Failure("stern_1", tension=1e12)),
             "bow_1 broken": (Failure("bow_1", time=0.0),)}
    sets = {name: TendonSet(layout, failures=f) for name, f in cases.items()}
    sets["linear law"] = TendonSet(Layout.load(args.layout, {"axial_law": "linear"}))
    for s in sets.values():  # compiled and warm
        s.advance(5)
    best = {name: float("inf") for name in sets}
    for _ in range(args.repeats):
        for name, s in sets.items():
            s.reset()
            start = time.perf_counter()
            s.advance(steps)
            best[name] = min(best[name], time.perf_counter() - start)
    print(f"{layout.name}, coupled, {args.duration:g} s ({steps} steps), Hs = "
          f"{layout.base.significant_wave_height:g} m, best of {args.repeats}")
    print(f"{'case':<16}{'us/step':>10}{'/ intact':>10}")
    for name, t in best.items():
        print(f"{name:<16}{1e6 * t / steps:10.1f}{t / best['intact']:10.3f}")


if __name__ == "__main__":
    main()
