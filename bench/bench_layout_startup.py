"""CPU seconds of a layout's start-up, with a warm numba cache, before and after in one run.

    .venv/bin/python bench/bench_layout_startup.py [--tree DIR ...] [--runs 3]

For every source tree (default: this one; give the tree of an older revision too, e.g. a
``git worktree`` of main, to compare in the same run) and every run, in a fresh process:

* ``stages``: CPU seconds (user + system, ``resource.getrusage``) of importing numpy, numba,
  the scipy parts the model uses (linalg, optimize, sparse.linalg, special), then the package,
  ``Layout.load`` of the default layout, building its ``TendonSet`` (coupled: the hull, the
  static equilibrium) and the first step;
* ``cli``: the whole ``python -m tlp_tether_sim layout --duration 0.02`` (one step, no
  output files), CPU of the child process;
* ``node``: the layout node from its start to its start line (``rclpy`` in the process),
  CPU of the child when the line is logged.

The first run of a tree also fills its numba cache if it is cold: read the later runs. Not
a test: CPU seconds on a shared machine vary with its load (caches, memory bandwidth).
Target (issue 21): at most 2 CPU seconds for the CLI to its first step and the node to its
start line.
"""

from __future__ import annotations

import argparse
import os
import resource
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

STAGES = r"""
import json, resource, sys
def cpu():
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime
out = {}
c = cpu()
import numpy
out["numpy"] = cpu() - c; c = cpu()
import numba
out["numba"] = cpu() - c; c = cpu()
import scipy.linalg, scipy.optimize, scipy.sparse.linalg, scipy.special
out["scipy"] = cpu() - c; c = cpu()
from tlp_tether_sim.model.layout import Layout
from tlp_tether_sim.model.tendon_set import TendonSet
out["package"] = cpu() - c; c = cpu()
layout = Layout.load("paper_tendon_mit_nrel_hull_layout.yaml", platform=sys.argv[1])
out["load"] = cpu() - c; c = cpu()
tendons = TendonSet(layout)
out["build"] = cpu() - c; c = cpu()
tendons.advance(1)
out["first step"] = cpu() - c
print(json.dumps(out))
"""

NODE = r"""
import resource, sys
import rclpy
from tlp_tether_sim.nodes.layout_simulator import LayoutSimulator
rclpy.init(args=["--ros-args", "-p", "platform:=" + sys.argv[1]])
node = LayoutSimulator()
r = resource.getrusage(resource.RUSAGE_SELF)
print(r.ru_utime + r.ru_stime)
node.destroy_node()
rclpy.try_shutdown()
"""


def child_cpu(command: list[str], tree: Path) -> tuple[float, str]:
    """CPU seconds of ``command`` run with ``tree`` first on the path, and its stdout."""
    env = dict(os.environ, PYTHONPATH=str(tree))
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    proc = subprocess.run(command, cwd=tree, env=env, capture_output=True, text=True,
                          timeout=600)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(command)} in {tree}: {proc.stderr[-2000:]}")
    return (after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime,
            proc.stdout)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tree", action="append", type=Path,
                        help="a source tree to measure (repeatable; default: this one)")
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--platform", default="coupled", choices=("coupled", "prescribed"))
    parser.add_argument("--no-node", action="store_true", help="skip the ROS node")
    args = parser.parse_args()
    trees = [t.resolve() for t in (args.tree or [ROOT])]
    py = sys.executable
    print(f"layout start-up, platform {args.platform}, CPU seconds (user + system)")
    for tree in trees:
        for run in range(args.runs):
            _, stages = child_cpu([py, "-c", STAGES, args.platform], tree)
            cli, _ = child_cpu([py, "-m", "tlp_tether_sim", "layout", "--platform",
                                args.platform, "--duration", "0.02"], tree)
            line = f"{tree}  run {run + 1}: stages {stages.strip()}  cli {cli:.2f}"
            if not args.no_node:
                _, node = child_cpu([py, "-c", NODE, args.platform], tree)
                line += f"  node {float(node.strip().splitlines()[-1]):.2f}"
            print(line, flush=True)


if __name__ == "__main__":
    main()
