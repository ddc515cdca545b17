"""Lock-step co-simulation: the same seed gives the same bag, byte for byte, under any load.

Simulator, controller and recorder run as three processes (real DDS between them, real
scheduling); the second run shares the cores with a busy-looping process on each.
"""

import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest
from geometry_msgs.msg import Vector3Stamped
from sensor_msgs.msg import JointState

from tlp_tether_sim.analysis.records import read_bag

from ros_helpers import Probe, ros_context, spin_for, spin_until

PERIOD, END = 0.2, 20.0
STATES = int(round(END / PERIOD)) + 1  # t = 0, 0.2, ..., 20


def node(module: str, namespace: str, *params: str) -> subprocess.Popen:
    args = [sys.executable, "-m", f"tlp_tether_sim.nodes.{module}", "--ros-args",
            "-r", f"__ns:={namespace}"]
    for p in params:
        args += ["-p", p]
    return subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def lockstep_run(folder: Path, namespace: str) -> Path:
    """One lock-step run of the feedback controller; returns the bag folder."""
    bag = folder / "bag"
    procs = [
        node("simulator", namespace, "sync:=true", f"control_period:={PERIOD}",
             f"end_time:={END}", "sync_subscribers:=3", "significant_wave_height:=15.0"),
        node("controller", namespace, "sync:=true", "mode:=feedback", "sync_subscribers:=1"),
        node("recorder", namespace, f"output:={bag}", f"lock_step_period:={PERIOD}"),
    ]
    try:
        with ros_context() as (ctx, ex):
            tips = f"{namespace}/tip_displacement"
            values = f"{namespace}/values"
            probe = Probe(ctx, {tips: Vector3Stamped, values: JointState})
            ex.add_node(probe)
            done = spin_until(ex, lambda: len(probe.msgs[tips]) >= STATES, 240)
            assert done, len(probe.msgs[tips])
            # the simulator has taken the controller's answer to the last state and said so
            # on values (the recorder, on the same reliable topic, gets it alike), then a
            # moment for its delivery there
            assert spin_until(ex, lambda: any(
                "tension_command" in m.name and m.header.stamp.sec >= int(END)
                for _, m in probe.msgs[values]), 60)
            spin_for(ex, 0.5)
    finally:
        outputs = []
        for p in reversed(procs):  # the recorder first: it closes the bag on SIGINT
            p.send_signal(signal.SIGINT)
            try:
                outputs.append(p.communicate(timeout=20)[0])
            except subprocess.TimeoutExpired:
                p.kill()
                outputs.append(p.communicate()[0])
    assert procs[2].returncode == 0, outputs[0]
    return bag


def test_same_seed_same_bag_byte_for_byte_whatever_the_load(tmp_path):
    quiet = lockstep_run(tmp_path / "quiet", "/lockstep")
    # one busy loop a core keeps every core busy: the nodes wait for their turn on each (more
    # hogs only burn more of the suite's CPU time)
    hogs = [subprocess.Popen([sys.executable, "-c", "while True: pass"])
            for _ in range(os.cpu_count() or 2)]
    try:
        loaded = lockstep_run(tmp_path / "loaded", "/lockstep")
    finally:
        for h in hogs:
            h.kill()
            h.wait()
    a = read_bag(quiet)
    tip, command = a.series["tip_transverse_displacement"], a.series["tension_command"]
    assert len(tip.values) == len(command.values) == STATES  # every state once, one answer
    assert tip.time[-1] == pytest.approx(END)
    assert len(set(command.values)) > 1  # the feedback loop acted: not a constant command
    assert messages(quiet) == messages(loaded)  # the same messages first, then the bytes
    files_a = sorted(p.relative_to(quiet) for p in quiet.rglob("*") if p.is_file())
    files_b = sorted(p.relative_to(loaded) for p in loaded.rglob("*") if p.is_file())
    assert files_a == files_b
    for name in files_a:
        if name.suffix == ".yaml":  # metadata names the bag folder: compare all but that
            continue
        assert (quiet / name).read_bytes() == (loaded / name).read_bytes(), name
    meta_a = (quiet / "metadata.yaml").read_text()
    meta_b = (loaded / "metadata.yaml").read_text()
    assert meta_a.replace(str(quiet), "") == meta_b.replace(str(loaded), "")
    assert_complete_and_at_each_step(loaded)


def messages(bag: Path) -> list[tuple[str, int, bytes]]:
    """(topic, log time [ns], data) of every message of a bag, in the file's order."""
    from rosbags.rosbag2 import Reader

    with Reader(bag) as reader:
        return [(conn.topic, log_ns, bytes(data)) for conn, log_ns, data in reader.messages()]


def assert_complete_and_at_each_step(bag: Path) -> None:
    """The bag of a loaded run: every value of every state from t = 0, each logged at the
    stamp of its state (its own header's), nothing logged at a time made from a count."""
    from rosbags.rosbag2 import Reader
    from rosbags.typesys import Stores, get_typestore

    store = get_typestore(Stores.ROS2_JAZZY)
    with Reader(bag) as reader:
        topics = {c.topic for c in reader.connections}
        for conn, log_ns, data in reader.messages():
            stamp = store.deserialize_cdr(data, conn.msgtype).header.stamp
            assert log_ns == stamp.sec * 1_000_000_000 + stamp.nanosec, conn.topic
    # no bare Float64 (they have no step of their own): their values are on the companion
    assert "/lockstep/values" in topics and "/lockstep/tension" not in topics
    record = read_bag(bag)
    states = [pytest.approx(k * PERIOD, abs=1e-9) for k in range(STATES)]
    for name in ("max_total_stress", "max_bending_stress", "max_axial_stress", "tension",
                 "wave_elevation", "utilisation", "tip_transverse_displacement",
                 "tension_command"):
        assert list(record.series[name].time) == states, name
    # the damage rate at the steps it is sampled, every 10 s of sim time
    assert list(record.series["fatigue_damage_rate"].time) == [pytest.approx(10.0),
                                                               pytest.approx(20.0)]

