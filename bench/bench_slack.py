"""Cost of the tension-only axial law in the coupled step, against the linear law, in one run.

    python bench/bench_slack.py [--layout FILE] [--duration 40] [--repeats 3]

The same coupled layout in its shipped sea (no tendon slack, so both laws give the same
numbers bit for bit) with ``axial_law: linear`` and ``tension_only``, interleaved ``repeats``
times (the fastest of each kept). Prints the cost per step and the ratio.

Not a test: read the ratio of one run (the machine may be shared).
"""

from __future__ import annotations

import argparse
import time

from tlp_tether_sim.model.layout import Layout
from tlp_tether_sim.model.tendon_set import TendonSet


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--layout", default="mit_nrel_tlp_benchmark_layout.yaml")
    parser.add_argument("--duration", type=float, default=40.0, help="simulated seconds [s]")
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    sets = {law: TendonSet(Layout.load(args.layout, {"axial_law": law}))
            for law in ("linear", "tension_only")}
    steps = int(round(args.duration / sets["linear"].layout.base.time_step))
    for s in sets.values():  # compiled and warm
        s.advance(5)
    best = {law: float("inf") for law in sets}
    for _ in range(args.repeats):
        for law, s in sets.items():
            s.reset()
            start = time.perf_counter()
            s.advance(steps)
            best[law] = min(best[law], time.perf_counter() - start)
    base = sets["linear"].layout.base
    print(f"{sets['linear'].layout.name}, coupled, {args.duration:g} s ({steps} steps), Hs = "
          f"{base.significant_wave_height:g} m, best of {args.repeats}")
    print(f"{'axial_law':<16}{'us/step':>10}{'/ linear':>10}")
    for law, t in best.items():
        print(f"{law:<16}{1e6 * t / steps:10.1f}{t / best['linear']:10.3f}")


if __name__ == "__main__":
    main()
