"""Recorder round trip: publish known messages, stop with SIGINT, read the bag with rosbags."""

import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest
from geometry_msgs.msg import Vector3Stamped
from rosbags.rosbag2 import Reader
from rosbags.typesys import Stores, get_typestore
from std_msgs.msg import Float64

from ros_helpers import ros_context, spin_for, spin_until


def _start(ns, bag, *extra):
    return subprocess.Popen([sys.executable, "-m", "tlp_tether_sim.nodes.recorder", "--ros-args",
                             "-r", f"__ns:={ns}", "-p", f"output:={bag}", *extra],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def _wait_recording(proc, timeout: float = 60.0) -> None:
    """Until the recorder logs its 'recording ...' line (its bag is open): a fixed wait let a
    signal reach a recorder still importing on a loaded machine, which then wrote no bag."""
    lines: list[str] = []
    started = threading.Event()

    def read() -> None:
        for line in proc.stdout:
            lines.append(line)
            if "recording " in line:
                started.set()
                return

    threading.Thread(target=read, daemon=True).start()
    assert started.wait(timeout), "the recorder did not start:\n" + "".join(lines)


def _stop(proc, sig=signal.SIGINT):
    proc.send_signal(sig)
    out, _ = proc.communicate(timeout=30)
    return out


@pytest.mark.parametrize("storage,sig", [("mcap", signal.SIGINT), ("sqlite3", signal.SIGTERM)])
def test_every_message_is_in_the_bag_after_a_signal(tmp_path, storage, sig):
    bag = tmp_path / "run"
    ns = f"/rec_{storage}"
    # bare Float64 (tension) too: outside lock-step a topic without a header is logged at
    # reception
    proc = _start(ns, bag, "-p", f"storage:={storage}",
                  "-p", "topics:=['tension', 'tip_displacement']")
    n_tension, n_tip = 300, 120
    try:
        with ros_context() as (ctx, ex):
            node = rclpy_node(ctx)
            ex.add_node(node)
            pub_t = node.create_publisher(Float64, f"{ns}/tension", 1000)
            pub_v = node.create_publisher(Vector3Stamped, f"{ns}/tip_displacement", 1000)
            assert spin_until(ex, lambda: pub_t.get_subscription_count() > 0
                              and pub_v.get_subscription_count() > 0, 60)
            spin_for(ex, 0.5)  # let discovery settle both ways
            for i in range(n_tension):
                pub_t.publish(Float64(data=1.0e7 + i))
                if i < n_tip:
                    m = Vector3Stamped()
                    m.header.stamp.sec = i
                    m.header.frame_id = "tether_anchor"
                    m.vector.x, m.vector.z = 0.01 * i, -0.001 * i
                    pub_v.publish(m)
                if i % 50 == 0:
                    spin_for(ex, 0.01)
            spin_for(ex, 1.5)
    finally:
        out = _stop(proc, sig)
    assert proc.returncode == 0, out
    store = get_typestore(Stores.ROS2_JAZZY)
    got = {"tension": [], "tip": []}
    with Reader(bag) as reader:
        assert list(bag.glob("*.mcap" if storage == "mcap" else "*.db3"))
        for conn, _, data in reader.messages():
            msg = store.deserialize_cdr(data, conn.msgtype)
            if conn.topic == f"{ns}/tension":
                got["tension"].append(msg.data)
            elif conn.topic == f"{ns}/tip_displacement":
                got["tip"].append((msg.header.stamp.sec, msg.vector.x, msg.vector.z))
    assert got["tension"] == [1.0e7 + i for i in range(n_tension)]
    assert got["tip"] == [(i, 0.01 * i, -0.001 * i) for i in range(n_tip)]
    assert f"{n_tension + n_tip} messages" in out


def test_overwrite_replaces_only_a_bag_this_recorder_wrote(tmp_path):
    foreign = tmp_path / "exists"
    foreign.mkdir()
    (foreign / "keep.txt").write_text("precious")
    proc = _start("/rec_ow", foreign)
    out, _ = proc.communicate(timeout=60)
    assert proc.returncode == 2 and "exists" in out
    # overwrite:=true does not remove what the recorder did not write: it names what is there
    proc = _start("/rec_ow", foreign, "-p", "overwrite:=true")
    out, _ = proc.communicate(timeout=60)
    assert proc.returncode == 2 and "keep.txt" in out and "not removing" in out
    assert (foreign / "keep.txt").read_text() == "precious"
    ours = tmp_path / "ours"
    for _ in range(2):  # the second run replaces the first run's bag
        proc = _start("/rec_ow", ours, "-p", "overwrite:=true")
        _wait_recording(proc)
        time.sleep(0.5)
        _stop(proc)
        assert proc.returncode == 0
        with Reader(ours) as reader:
            assert reader.message_count == 0


def rclpy_node(ctx):
    from rclpy.node import Node

    return Node("bag_publisher", context=ctx)


def test_simulator_run_recorded_in_process_then_plotted(tmp_path):
    from rclpy.parameter import Parameter

    from tlp_tether_sim.analysis.records import read_bag
    from tlp_tether_sim.nodes.recorder import Recorder
    from tlp_tether_sim.nodes.simulator import Simulator

    bag = tmp_path / "sim_bag"
    with ros_context() as (ctx, ex):
        sim = Simulator(context=ctx, namespace="/recsim", parameter_overrides=[
            Parameter("real_time_factor", value=20.0)])
        rec = Recorder(context=ctx, namespace="/recsim",
                       parameter_overrides=[Parameter("output", value=str(bag))])
        for n in (sim, rec):
            ex.add_node(n)
        assert spin_until(ex, lambda: rec.written.get("/recsim/tip_displacement", 0) > 500, 60)
        sim.destroy_node()
        spin_for(ex, 0.3)
        rec.close()
        written = dict(rec.written)
        assert written == rec.received
    run = read_bag(bag, namespace="/recsim")
    assert len(run["tip_transverse_displacement"].values) == written["/recsim/tip_displacement"]
    # the scalars from their stamped companion: one per state, at the tip's stamps
    assert np.array_equal(run["tension"].time, run["tip_transverse_displacement"].time)
    t = run["tip_axial_displacement"].time
    assert np.all(np.diff(t) > 0)  # sim-time stamps
    from cli_helpers import cli  # plot's entry in-process (test_analysis starts it whole)

    out = cli("plot", bag, "--out", tmp_path / "figs", timeout=300)
    assert out.returncode == 0, out.stderr
    assert (tmp_path / "figs" / "psd.png").is_file()
    assert "tip_transverse_displacement" in out.stdout
