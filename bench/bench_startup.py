"""Start-up of every entry point with a warm numba cache, and what a cold cache costs.

    .venv/bin/python bench/bench_startup.py [--runs 3] [--prefix install/tlp_tether_sim]
    .venv/bin/python bench/bench_startup.py --tree /tmp/base --tree . [--runs 3]
    .venv/bin/python bench/bench_startup.py --compile

Warm (the default): for each run, every node (``simulator``, ``layout_simulator``,
``controller``) started as its own process, as ``ros2 run`` starts it: the wall time to its
first message received by a subscriber in this process (which adds DDS discovery) and the
node's CPU time then (``/proc/<pid>/stat``); then CLI commands run whole (``modes``, a 1 s
``simulate``, a 1 s ``layout``, ``--help``): wall and CPU (of the child). ``--prefix`` starts
the executables a ``colcon build`` installed under that prefix (``lib/tlp_tether_sim/<exe>``,
its ``site-packages`` first on the path) instead of ``python -m``: the first run after a build
is then the start from ``colcon build`` to the first message. ``--tree DIR`` (repeatable)
starts the package of each source tree instead (``PYTHONPATH`` and the working folder), the
trees taking turns at every entry point of every run: a change against its baseline (a
``git worktree`` of the older commit, its numba cache warmed first) under the same load.
The probe subscribes each node's first topic with the type :mod:`tlp_tether_sim.interface`
gives it.

``--compile``: :func:`tlp_tether_sim.warm.warm` in a fresh process with an empty
numba cache (``NUMBA_CACHE_DIR`` in a temporary folder): the CPU seconds numba spends per
function (its own share, without the functions it compiles for it), the 25 largest and the
total, i.e. what a cold start or an install costs and where it goes.

Targets (issue 26): warm, every entry point <= 1.5 s wall on a quiet machine and <= 2 CPU s;
from ``colcon build`` to the first message <= 10 CPU s. Not a test: timing on a shared machine
is noisy; say how loaded it was.
"""

from __future__ import annotations

import argparse
import importlib
import os
import resource
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

sys.path.insert(0, os.path.dirname(__file__))
from bench_node_cpu import cpu_seconds, stop  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
from tlp_tether_sim.interface import (LAYOUT_TOPICS, TENDONS_SUMMARY, TENSION_COMMAND,  # noqa: E402
                                      TIP_DISPLACEMENT, TOPIC_BY_NAME)

COMPILE_COST = r"""
import sys, time
from collections import defaultdict
from numba.core import event

class Costs(event.Listener):
    def __init__(self):
        self.stack, self.own, self.count = [], defaultdict(float), defaultdict(int)
    def on_start(self, e):
        f = e.data["dispatcher"].py_func
        self.stack.append([f"{f.__module__}.{f.__qualname__}", time.process_time(), 0.0])
    def on_end(self, e):
        name, t0, inner = self.stack.pop()
        spent = time.process_time() - t0
        self.own[name] += spent - inner
        self.count[name] += 1
        if self.stack:
            self.stack[-1][2] += spent

costs = Costs()
event.register("numba:compile", costs)
from tlp_tether_sim.warm import warm
total = warm()
rows = sorted(costs.own.items(), key=lambda kv: -kv[1])
print(f"{'function (numba compiles, own CPU s)':72s}{'CPU s':>8}{'n':>4}")
for name, spent in rows[:25]:
    print(f"{name[-72:]:72s}{spent:8.2f}{costs.count[name]:4d}")
print(f"{len(rows)} functions; compiling {sum(costs.own.values()):.1f} CPU s of warm() "
      f"{total:.1f} CPU s")
"""

#: (executable, the topic it publishes first): each topic's type is the one the package's
#: interface gives it (so the probe subscribes what the node publishes).
NODES = (("simulator", TIP_DISPLACEMENT), ("layout_simulator", TENDONS_SUMMARY),
         ("controller", TENSION_COMMAND))
#: CLI commands run whole (short runs: their start-up and little else).
COMMANDS = (["--help"], ["modes"], ["simulate", "--duration", "1", "--out", "{tmp}/s.csv"],
            ["layout", "--duration", "1", "--out", "{tmp}/layout"])


def message_type(topic: str) -> type:
    """The message class of ``topic`` (a simulator's or the layout simulator's), from its
    ``package/msg/Type`` in :mod:`tlp_tether_sim.interface`."""
    kind = {**TOPIC_BY_NAME, **{t.name: t for t in LAYOUT_TOPICS}}[topic].type
    package, _, name = kind.rpartition("/")
    return getattr(importlib.import_module(package.replace("/", ".")), name)


def node_command(name: str, prefix: Path | None) -> list[str]:
    if prefix is None:
        return [sys.executable, "-m", f"tlp_tether_sim.nodes.{name}"]
    return [str(prefix / "lib" / "tlp_tether_sim" / name)]


def child_env(prefix: Path | None, tree: Path | None = None) -> dict:
    """The environment of an entry point's process: ``prefix``'s install first on the path,
    or the source ``tree`` (its package then wins over the venv's editable install)."""
    env = dict(os.environ, ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")
    if prefix is not None:
        site = next(prefix.glob("lib/python*/site-packages"))
        env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(site), env.get("PYTHONPATH")]))
        env["AMENT_PREFIX_PATH"] = os.pathsep.join(
            filter(None, [str(prefix), env.get("AMENT_PREFIX_PATH")]))
    elif tree is not None:
        env["PYTHONPATH"] = str(tree)
    return env


def node_start(command: list[str], env: dict, received: threading.Event,
               cwd: Path | None = None) -> tuple[float, float]:
    """(wall seconds to the first message received, the node's CPU seconds then)."""
    received.clear()
    t0 = time.monotonic()
    proc = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            env=env, cwd=cwd)
    try:
        if not received.wait(300.0):
            return float("nan"), cpu_seconds(proc.pid)
        return time.monotonic() - t0, cpu_seconds(proc.pid)
    finally:
        stop(proc)


def command_run(arguments: list[str], env: dict, cwd: Path | None = None
                ) -> tuple[float, float]:
    """(wall seconds, child CPU seconds) of one whole CLI run."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    subprocess.run([sys.executable, "-m", "tlp_tether_sim", *arguments], check=True, env=env,
                   cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    wall = time.monotonic() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime + after.ru_stime) - (before.ru_utime + before.ru_stime)


def compile_costs() -> None:
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache)
        subprocess.run([sys.executable, "-c", COMPILE_COST], check=True, env=env)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--pause", type=float, default=3.0,
                        help="seconds between runs (a node restarted at once on the same DDS "
                             "ports is sometimes discovered seconds late)")
    parser.add_argument("--prefix", type=Path,
                        help="a colcon install prefix (install/tlp_tether_sim): start its nodes")
    parser.add_argument("--tree", action="append", type=Path,
                        help="a source tree to start (repeatable: the trees take turns at "
                             "every entry point of every run; default: the installed package)")
    parser.add_argument("--compile", action="store_true",
                        help="the cold cache's compile cost per function instead")
    args = parser.parse_args()
    if args.compile:
        compile_costs()
        return
    if args.prefix is not None and args.tree:
        parser.error("--prefix and --tree: give one")

    import rclpy
    from rclpy.node import Node

    rclpy.init()
    probe = Node("startup_probe")
    received = threading.Event()
    for _, topic in NODES:
        probe.create_subscription(message_type(topic), topic, lambda _: received.set(), 10)
    threading.Thread(target=rclpy.spin, args=(probe,), daemon=True).start()
    trees = [t.resolve() for t in args.tree] if args.tree else [None]
    tag = {tree: (f"  [{tree}]" if len(trees) > 1 else "") for tree in trees}
    env = {tree: child_env(args.prefix, tree) for tree in trees}
    results: dict[tuple[str, Path | None], list[tuple[float, float]]] = {}
    print(f"{'run':>4} {'entry point':32s}{'wall [s]':>10}{'CPU [s]':>9}")
    with tempfile.TemporaryDirectory() as tmp:
        for run in range(args.runs):
            for name, _ in NODES:
                for tree in trees:
                    wall, cpu = node_start(node_command(name, args.prefix), env[tree],
                                           received, tree)
                    results.setdefault((name, tree), []).append((wall, cpu))
                    print(f"{run + 1:4d} {name + ' (first message)':32s}{wall:10.3f}"
                          f"{cpu:9.2f}{tag[tree]}", flush=True)
                    time.sleep(args.pause)
            for i, tree in enumerate(trees):
                folder = Path(tmp) / f"run{run + 1}_{i}"  # the commands refuse to overwrite
                folder.mkdir()
            for arguments in COMMANDS:
                for i, tree in enumerate(trees):
                    line = [a.format(tmp=Path(tmp) / f"run{run + 1}_{i}") for a in arguments]
                    wall, cpu = command_run(line, env[tree], tree)
                    label = " ".join(arguments[:1])
                    results.setdefault((label, tree), []).append((wall, cpu))
                    print(f"{run + 1:4d} {label:32s}{wall:10.3f}{cpu:9.2f}{tag[tree]}",
                          flush=True)
    print("\nevery run, wall / CPU [s]:")
    for (label, tree), rows in results.items():
        runs = ", ".join(f"{w:.2f} / {c:.2f}" for w, c in rows)
        print(f"  {label:18s}{runs}{tag[tree]}")
    print("(targets with a warm cache: <= 1.5 s wall on a quiet machine, <= 2 CPU s; the load "
          f"average was {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores at the end)")


if __name__ == "__main__":
    main()
