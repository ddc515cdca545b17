"""CPU of the simulator node at real time against a bare rclpy executor, in the same run.

    .venv/bin/python bench/bench_node_cpu.py [--nodes 100] [--seconds 30] [--repeat 3]
        [--layout-tendons 16 --layout-nodes 50 --hs 15 [--layout-base mit_nrel_tlp_tendon]]
        [--benchmark [--benchmark-hs 3 --tp 8] [--benchmark-fail bow_1@5]]
        [--heading 30 [--spreading cos2s]]

The ``tlp_tendon`` preset (its top moved by the platform's RAOs, in a JONSWAP sea with a
current) runs at the same N beside the force-driven tether. With ``--layout-tendons T`` the
layout_simulator with T tendons of N = ``--layout-nodes`` on the coupled MIT/NREL hull (the
layouts of ``bench_layout.py``) in a JONSWAP sea of ``--hs``
joins the cases, publishing every tendon's topics at 50 Hz (``--layout-base
mit_nrel_tlp_tendon``: the benchmark's own tendon instead of the paper's). ``--heading`` turns
every layout's waves and current (its tendons in 3-D, its hull in six degrees of freedom),
``--spreading cos2s`` spreads them. With ``--benchmark`` the
layout_simulator runs the benchmark as published (``mit_nrel_tlp_benchmark_layout``, its 8 tendons
at N = ``--layout-nodes``) in a JONSWAP sea of ``--benchmark-hs`` and ``--tp`` (default 3 m, 8 s: a
stern tendon buckles at 28 s in its own 6 m, 10 s sea at N = 50 on the strip theory), twice: on the
strip theory and on the panel data with the sum-frequency loads (``hydrodynamics:
mit_nrel_tlp_hydro.npz``, ``second_order_loads: true``); ``--benchmark-fail NAME@TIME`` adds the
strip-theory case with that tendon broken at TIME [s] of sim time (the layout node's
``failures``; TIME within the warm-up, so the window sees the damaged platform).

Each case runs as its own process (as ``ros2 run`` starts it), warms up, and is measured from
``/proc/<pid>/stat`` (user + system time) over a window; the cases alternate, so a noisy
machine shows in both. The baseline is the floor of any rclpy node paced by the executor: one
20 ms timer and nothing else. Linux only (``/proc``).
"""

from __future__ import annotations

import argparse
import os
import signal
import subprocess
import sys
import time

BARE = """
import rclpy
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
rclpy.init()
node = Node("bare_executor")
node.create_timer(0.02, lambda: None, clock=Clock(clock_type=ClockType.STEADY_TIME))
try:
    rclpy.spin(node)
except KeyboardInterrupt:
    pass
"""


def cpu_seconds(pid: int) -> float:
    """User + system CPU time of a process [s]."""
    with open(f"/proc/{pid}/stat") as fh:
        fields = fh.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


class Pace:
    """The simulators' own word on their pace, from ``/diagnostics`` (a status with an
    ``achieved_real_time_factor``, published at 1 Hz): every achieved real-time factor seen
    and the ``dropped_steps`` count, while :meth:`watch` spins."""

    def __init__(self) -> None:
        import rclpy
        from diagnostic_msgs.msg import DiagnosticArray

        self.rclpy = rclpy
        rclpy.init()
        self.node = rclpy.create_node("bench_node_cpu_pace")
        self.node.create_subscription(DiagnosticArray, "/diagnostics", self._take, 10)
        self.achieved: list[float] = []
        self.dropped: list[int] = []
        self.sim_time = 0.0

    def _take(self, msg) -> None:
        for status in msg.status:
            values = {kv.key: kv.value for kv in status.values}
            if "achieved_real_time_factor" in values:
                self.achieved.append(float(values["achieved_real_time_factor"]))
                self.dropped.append(int(values["dropped_steps"]))
                self.sim_time = float(values["sim_time_s"])

    def wait_running(self, limit: float) -> float:
        """Spin until a simulator says it has stepped (sim time > 0) or ``limit`` [s] passes;
        the wall time waited [s]."""
        t0 = time.monotonic()
        self.sim_time = 0.0
        while self.sim_time <= 0.0 and time.monotonic() - t0 < limit:
            self.rclpy.spin_once(self.node, timeout_sec=0.2)
        return time.monotonic() - t0

    def watch(self, seconds: float) -> None:
        """Take the statuses for ``seconds`` [s]."""
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.rclpy.spin_once(self.node, timeout_sec=min(0.2, max(end - time.monotonic(),
                                                                     0.0)))

    def window(self) -> tuple[float, float, int]:
        """The mean and the least achieved real-time factor of the statuses seen (each over
        its 1 s; nan: none) and the steps dropped from the first status to the last; the
        record starts anew."""
        nan = float("nan")
        out = ((sum(self.achieved) / len(self.achieved) if self.achieved else nan),
               (min(self.achieved) if self.achieved else nan),
               (self.dropped[-1] - self.dropped[0] if self.dropped else 0))
        self.achieved, self.dropped = [], []
        return out

    def close(self) -> None:
        self.node.destroy_node()
        self.rclpy.shutdown()


def measure(args: list[str], warm_up: float, seconds: float,
            pace: Pace | None = None) -> float:
    """Share of one core [%] used by the process ``args`` over ``seconds`` after ``warm_up``
    (``pace`` watching its diagnostics over the same window)."""
    env = dict(os.environ, ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")
    proc = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
    try:
        if pace is not None:  # the warm-up counted from the first step (start-up varies)
            pace.wait_running(300.0)
            pace.watch(warm_up)
            pace.window()
        else:
            time.sleep(warm_up)
        c0, t0 = cpu_seconds(proc.pid), time.monotonic()
        if pace is not None:
            pace.watch(seconds)
        else:
            time.sleep(seconds)
        c1, t1 = cpu_seconds(proc.pid), time.monotonic()
    finally:
        stop(proc)
    return 100.0 * (c1 - c0) / (t1 - t0)


def stop(proc: subprocess.Popen) -> None:
    """Ctrl-C a node's process, as ``ros2 run`` would get it; killed if not gone in 10 s."""
    proc.send_signal(signal.SIGINT)
    try:
        proc.wait(10)
    except subprocess.TimeoutExpired:
        proc.kill()


#: The layouts of ``--layout-tendons``: the base tendon and the layout file of its hull.
LAYOUT_BASES = {"tlp_tendon": "paper_tendon_mit_nrel_hull_layout.yaml",
                "mit_nrel_tlp_tendon": "mit_nrel_tlp_benchmark_layout.yaml"}


def layout_file(count: int, folder: str, base: str = "tlp_tendon") -> str:
    """A layout file of ``count`` tendons of ``base`` (:data:`LAYOUT_BASES`) on the coupled
    hull (bench_layout's), in ``folder``."""
    import yaml

    sys.path.insert(0, os.path.dirname(__file__))
    from bench_layout import coupled_layout

    lay = coupled_layout(count, {}, path=LAYOUT_BASES[base])
    path = os.path.join(folder, f"coupled_{count}_{base}.yaml")
    with open(path, "w") as fh:
        yaml.safe_dump({"name": lay.name.replace(" ", "_"), "base": base,
                        "platform": "coupled", "hull": str(lay.hull),
                        "tendons": [{"name": t.name, "x": t.x, "y": t.y,
                                     "overrides": {"tension": t.params.tension}}
                                    for t in lay.tendons]}, fh)
    return path


def benchmark_file(folder: str, panel: bool) -> str:
    """The benchmark layout with its files' paths absolute, on the panel data with the
    sum-frequency loads when ``panel``, in ``folder``."""
    import yaml

    from tlp_tether_sim.model.presets import config_dir

    doc = yaml.safe_load((config_dir() / "mit_nrel_tlp_benchmark_layout.yaml").read_text())
    for key in ("hull", "platform_rao"):
        doc[key] = str(config_dir() / doc[key])
    if panel:
        doc.update(hydrodynamics=str(config_dir() / "mit_nrel_tlp_hydro.npz"),
                   second_order_loads=True)
    path = os.path.join(folder, f"benchmark_{'panel' if panel else 'strip'}.yaml")
    with open(path, "w") as fh:
        yaml.safe_dump(doc, fh)
    return path


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--nodes", type=int, default=100)
    parser.add_argument("--seconds", type=float, default=30.0)
    parser.add_argument("--warm-up", type=float, default=10.0)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--layout-tendons", type=int, default=0)
    parser.add_argument("--layout-nodes", type=int, default=50)
    parser.add_argument("--hs", type=float, default=15.0)
    parser.add_argument("--layout-base", default="tlp_tendon", choices=sorted(LAYOUT_BASES),
                        help="the tendon of --layout-tendons: the paper's steel tendon or the "
                        "benchmark's (Hs at most 9.2 m in its Tp = 10 s sea)")
    parser.add_argument("--heading", type=float, default=None,
                        help="the layouts' wave and current heading [deg]: their tendons in "
                        "3-D and the hull in six degrees of freedom (default: the files')")
    parser.add_argument("--spreading", default=None, help="the layouts' spreading (cos2s)")
    parser.add_argument("--benchmark", action="store_true",
                        help="the benchmark's 8 tendons on the strip theory and on the panel "
                        "data with the sum-frequency loads")
    parser.add_argument("--benchmark-hs", type=float, default=3.0)
    parser.add_argument("--tp", type=float, default=8.0)
    parser.add_argument("--benchmark-fail", default=None, metavar="NAME@TIME",
                        help="with --benchmark: also the strip-theory case with NAME broken at "
                        "TIME [s] (the layout node's failures parameter)")
    parser.add_argument("--pace", action="store_true",
                        help="also each simulator's achieved real-time factor and dropped steps "
                        "from its /diagnostics over the window (needs rclpy here)")
    parser.add_argument("--only-layouts", action="store_true",
                        help="leave out the single simulators (the bare executor stays)")
    args = parser.parse_args()
    cases = {
        "bare executor, one 20 ms timer": [sys.executable, "-c", BARE],
        f"simulator N = {args.nodes}, 50 Hz publishing": [
            sys.executable, "-m", "tlp_tether_sim.nodes.simulator", "--ros-args",
            "-p", f"nodes:={args.nodes}"],
        f"tlp_tendon (moving top) N = {args.nodes}, 50 Hz": [
            sys.executable, "-m", "tlp_tether_sim.nodes.simulator", "--ros-args",
            "-p", "preset:=tlp_tendon", "-p", f"nodes:={args.nodes}"],
        f"simulator N = {args.nodes}, publishing at 1 Hz": [
            sys.executable, "-m", "tlp_tether_sim.nodes.simulator", "--ros-args",
            "-p", f"nodes:={args.nodes}", "-p", "publish_rate:=1.0", "-p", "shape_rate:=0.0"],
    }
    if args.only_layouts:
        cases = dict(list(cases.items())[:1])
    import tempfile

    folder = tempfile.mkdtemp()
    if args.benchmark:
        for panel, label in ((False, "strip theory"), (True, "panel + second order")):
            cases[f"benchmark 8 x N = {args.layout_nodes}, {label}"] = [
                sys.executable, "-m", "tlp_tether_sim.nodes.layout_simulator", "--ros-args",
                "-p", f"layout:={benchmark_file(folder, panel)}",
                "-p", f"nodes:={args.layout_nodes}",
                "-p", f"significant_wave_height:={args.benchmark_hs}",
                "-p", f"peak_period:={args.tp}"]
        if args.benchmark_fail:
            intact = cases[f"benchmark 8 x N = {args.layout_nodes}, strip theory"]
            cases[f"benchmark, strip theory, {args.benchmark_fail}"] = intact + [
                "-p", f"failures:={args.benchmark_fail}"]
    sea = [] if args.heading is None else ["-p", f"wave_heading:={args.heading}",
                                           "-p", f"current_heading:={args.heading}"]
    if args.spreading is not None:
        sea += ["-p", f"spreading:={args.spreading}"]
    if sea:  # every layout case in that sea
        for command in (c for c in cases.values() if "layout_simulator" in c[2]):
            command += sea
    if args.layout_tendons:
        path = layout_file(args.layout_tendons, folder, args.layout_base)
        label = "" if args.layout_base == "tlp_tendon" else f" {args.layout_base}"
        cases[f"layout {args.layout_tendons}{label} x N = {args.layout_nodes}, Hs {args.hs:g}, "
              "50 Hz"] = [
            sys.executable, "-m", "tlp_tether_sim.nodes.layout_simulator", "--ros-args",
            "-p", f"layout:={path}", "-p", f"nodes:={args.layout_nodes}",
            "-p", f"significant_wave_height:={args.hs}", *sea]
    pace = Pace() if args.pace else None
    results: dict[str, list[float]] = {name: [] for name in cases}
    load = [os.getloadavg()[0]]
    for _ in range(args.repeat):
        for name, command in cases.items():
            watched = pace if command[1] != "-c" else None  # the bare executor says nothing
            results[name].append(measure(command, args.warm_up, args.seconds, watched))
            note = ""
            if watched is not None:
                mean, least, dropped = pace.window()
                note = (f"  (achieved real-time factor {mean:.3f} mean, {least:.3g} least over "
                        f"1 s, {dropped} steps dropped)")
            print(f"{name:<52} {results[name][-1]:6.2f} % of one core{note}", flush=True)
            load.append(os.getloadavg()[0])
    if pace is not None:
        pace.close()
    print(f"load average (1 min) over the run: {min(load):.1f} to {max(load):.1f} on "
          f"{os.cpu_count()} cores")
    print(f"\n{'case':<52} {'% of one core over ' + str(args.repeat) + ' runs'}")
    for name, values in results.items():
        print(f"{name:<52} " + ", ".join(f"{v:.2f}" for v in values)
              + f"  (median {sorted(values)[len(values) // 2]:.2f})")
    print("(targets: the simulator at N = 100 with 50 Hz publishing <= 5 % of one core, with a "
          "moving top the same budget; a 16-tendon coupled layout <= 50 %; the benchmark's 8 "
          "tendons at N = 50 on the panel data with the sum-frequency loads <= 50 %)")


if __name__ == "__main__":
    main()
