"""The layout simulator node in-process: every tendon's topics, the summary, the platform's pose,
per-tendon commands and their limits, diagnostics, reset."""

from __future__ import annotations

import math

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import PoseStamped, Vector3Stamped
from nav_msgs.msg import Path
from rclpy.parameter import Parameter
from std_msgs.msg import Float64
from std_srvs.srv import SetBool, Trigger
from visualization_msgs.msg import MarkerArray

from tlp_tether_sim import interface as ifc
from tlp_tether_sim.model import ParameterError
from tlp_tether_sim.model.damaged import damaged_condition
from tlp_tether_sim.model.layout import Layout
from tlp_tether_sim.nodes.layout_simulator import LayoutSimulator
from tlp_tether_sim.nodes.ros_time import from_msg

from ros_helpers import Probe, call, ros_context, spin_until

NAMES = Layout.load("paper_tendon_mit_nrel_hull_layout.yaml").names
PER_TENDON = {ifc.TIP_DISPLACEMENT: Vector3Stamped, ifc.STRESS_TOTAL: Float64,
              ifc.TENSION: Float64, ifc.UTILISATION: Float64, ifc.TOP_FORCE: Vector3Stamped,
              ifc.TETHER_SHAPE: Path}


def make(context, **params):
    # the hybrid, whose steel tendons are within their allowables (the default layout, the
    # benchmark as published, is over them: its diagnostics warn)
    params.setdefault("layout", "paper_tendon_mit_nrel_hull_layout.yaml")
    return LayoutSimulator(context=context, parameter_overrides=[
        Parameter(k, value=v) for k, v in params.items()])


def test_every_tendon_publishes_and_the_summary_and_platform_pose_follow():
    topics = {ifc.tendon_topic(n, t): m for n in NAMES for t, m in PER_TENDON.items()}
    topics.update({ifc.TENDONS_SUMMARY: DiagnosticArray, ifc.TENDONS_MIN_TENSION: Float64,
                   ifc.TENDONS_MAX_UTILISATION: Float64, ifc.PLATFORM_POSE: PoseStamped,
                   ifc.DIAGNOSTICS: DiagnosticArray, ifc.TENDONS_MARKERS: MarkerArray})
    with ros_context() as (ctx, ex):
        node = make(ctx, nodes=10, real_time_factor=0.0, shape_rate=5.0, marker_rate=5.0)
        probe = Probe(ctx, topics)
        for n in (node, probe):
            ex.add_node(n)
        assert spin_until(ex, lambda: all(len(m) > 5 for m in probe.msgs.values()), 60), {
            t: len(m) for t, m in probe.msgs.items() if len(m) <= 5}
        # every tendon's tension, at the summary's stamps, and the summary's minimum among them
        array = probe.last(ifc.TENDONS_SUMMARY)
        summary, = array.status
        values = {kv.key: kv.value for kv in summary.values}
        assert from_msg(array.header.stamp) == pytest.approx(float(values["time_s"]), abs=1e-9)
        assert values["most_loaded"] in NAMES and values["least_tensioned"] in NAMES
        tensions = {n: probe.last(ifc.tendon_topic(n, ifc.TENSION)).data for n in NAMES}
        assert all(2e6 < t < 6e6 for t in tensions.values())
        assert float(values["min_tension_n"]) > 0 and summary.level == DiagnosticStatus.OK
        tip = probe.last(ifc.tendon_topic("bow_1", ifc.TIP_DISPLACEMENT))
        assert tip.header.frame_id == "tether_anchor_bow_1"  # at its own anchor
        stamps = [from_msg(m.header.stamp) for _, m in
                  probe.msgs[ifc.tendon_topic("stern_2", ifc.TIP_DISPLACEMENT)]]
        assert np.all(np.diff(stamps) > 0)
        shape = probe.last(ifc.tendon_topic("port_1", ifc.TETHER_SHAPE))
        assert len(shape.poses) == 11
        force = probe.last(ifc.tendon_topic("bow_1", ifc.TOP_FORCE))
        assert force.vector.z < -1e6  # the tendon pulls the platform down
        # the coupled platform's pose: surging metres in the waves about its offset down-current,
        # a pitch of a fraction of a degree
        poses = [m for _, m in probe.msgs[ifc.PLATFORM_POSE]]
        assert node.tendons.coupled.static_position[0] > 0.1
        assert all(abs(m.pose.position.x) < 5.0 for m in poses)
        assert len({m.pose.position.x for m in poses}) == len(poses)  # it moves
        assert all(abs(2.0 * math.asin(m.pose.orientation.y)) < 0.01 for m in poses)
        # the full pose: a unit quaternion, here pitch alone (planar tendons in a head sea)
        for m in poses:
            o = m.pose.orientation
            assert o.x * o.x + o.y * o.y + o.z * o.z + o.w * o.w == pytest.approx(1.0)
            assert o.x == 0.0 and o.z == 0.0 and m.pose.position.y == 0.0
        # the markers: a line per tendon from its anchor to its connector, the column
        markers = probe.last(ifc.TENDONS_MARKERS).markers
        lines = [m for m in markers if m.ns == "tendons"]
        assert len(lines) == len(NAMES) and all(len(m.points) == 11 for m in lines)
        assert [m.ns for m in markers].count("hull") == 1
        assert all(m.header.frame_id == "tether_anchor" for m in markers)
        bow = lines[NAMES.index("bow_1")]
        assert bow.points[-1].z == pytest.approx(-55.0, abs=0.5)
        assert bow.points[-1].x == pytest.approx(27.0, abs=5.0)
        # diagnostics: one status per tendon, the platform's and the run's
        diag = probe.last(ifc.DIAGNOSTICS)
        names = [s.name for s in diag.status]
        assert sum("tendon " in n for n in names) == len(NAMES)
        assert any(n.endswith("platform") for n in names)
        assert all(s.level == DiagnosticStatus.OK for s in diag.status), [
            (s.name, s.message) for s in diag.status]


def test_every_tendon_publishes_its_live_fatigue_damage_rate():
    # the node's rate (streaming rainflow at every section, fed block by block) against the same
    # layout stepped offline and counted in one piece, between the same two sample times
    from tlp_tether_sim.analysis.design import fatigue_counter
    from tlp_tether_sim.model.tendon_set import TendonSet

    topics = {ifc.tendon_topic(n, ifc.DAMAGE_RATE): Float64 for n in NAMES}
    with ros_context() as (ctx, ex):
        node = make(ctx, nodes=10, real_time_factor=0.0, fatigue_window=86400.0)
        probe = Probe(ctx, topics)
        for n in (node, probe):
            ex.add_node(n)
        assert spin_until(ex, lambda: all(len(m) >= 3 for m in probe.msgs.values()), 90)
        with node._lock:
            samples = {n: list(node._damage[n]._samples) for n in NAMES}
            rates = {n: node._damage[n].rate for n in NAMES}
    dt = node.layout.base.time_step
    name = "stern_1"
    (t1, d1), (t2, d2) = samples[name][0], samples[name][-1]
    offline = TendonSet(Layout.load("paper_tendon_mit_nrel_hull_layout.yaml", {"nodes": 10}))
    counter = fatigue_counter(offline.layout.tendons[NAMES.index(name)].params)
    counter.feed(offline.advance(int(round(t1 / dt)), stresses=True).stresses[name])
    first = counter.closed_damage.copy()
    np.testing.assert_allclose(first, d1, rtol=1e-9, atol=0)
    counter.feed(offline.advance(int(round((t2 - t1) / dt)), stresses=True).stresses[name])
    np.testing.assert_allclose(counter.closed_damage, d2, rtol=1e-9, atol=0)
    expected = np.max((counter.closed_damage - first) / (t2 - t1))
    assert expected > 0 and t2 - t1 >= 10.0 - 1e-9
    assert rates[name] == pytest.approx(expected, rel=1e-9)
    assert all(r > 0 for r in rates.values())
    assert probe.msgs[ifc.tendon_topic(name, ifc.DAMAGE_RATE)][-1][1].data > 0


def test_tension_commands_are_refused_in_motion_and_guarded_in_force(tmp_path):
    with ros_context() as (ctx, ex):
        node = make(ctx, nodes=10, real_time_factor=0.0)
        probe = Probe(ctx, {})
        ex.add_node(node)
        ex.add_node(probe)
        pub = probe.create_publisher(Float64, ifc.tendon_topic("bow_1", ifc.TENSION_COMMAND),
                                     10)
        assert spin_until(ex, lambda: pub.get_subscription_count() > 0, 10)
        pub.publish(Float64(data=4.0e6))
        assert spin_until(ex, lambda: node.refused_commands == 1, 10)
    # a force-driven layout: the paper's tether twice; a command outside the tendon's limits
    # is refused, one inside moves that tendon's tension (slew-limited) and not the other's
    layout = tmp_path / "two.yaml"
    layout.write_text("base: tether\ntendons: [{name: a, x: 0, y: 0}, {name: b, x: 30, y: 0}]\n")
    with ros_context() as (ctx, ex):
        node = make(ctx, layout=str(layout), nodes=14, significant_wave_height=0.0)
        probe = Probe(ctx, {ifc.tendon_topic(n, ifc.TENSION): Float64 for n in "ab"})
        ex.add_node(node)
        ex.add_node(probe)
        pub = probe.create_publisher(Float64, ifc.tendon_topic("a", ifc.TENSION_COMMAND), 10)
        assert spin_until(ex, lambda: pub.get_subscription_count() > 0, 10)
        base = node.layout.base
        pub.publish(Float64(data=10.0 * base.tension_max))
        assert spin_until(ex, lambda: node.refused_commands == 1, 10)
        target = base.tension * 1.02
        pub.publish(Float64(data=target))
        assert spin_until(ex, lambda: node.commands["a"] == target, 10)
        assert spin_until(ex, lambda: probe.msgs[ifc.tendon_topic("a", ifc.TENSION)] and abs(
            probe.last(ifc.tendon_topic("a", ifc.TENSION)).data - target) < 1.0, 30)
        assert probe.last(ifc.tendon_topic("b", ifc.TENSION)).data == pytest.approx(
            base.tension)
        rises = np.diff([m.data for _, m in probe.msgs[ifc.tendon_topic("a", ifc.TENSION)]])
        assert rises.max() <= base.tension_rate_limit * base.time_step * 1.000001


def test_bad_start_up_input_is_refused_with_the_reason_and_reset_restarts():
    with ros_context() as (ctx, ex):
        with pytest.raises(ParameterError, match="platform' = 'floating'"):
            make(ctx, platform="floating")
        with pytest.raises(ParameterError, match="no_such_layout"):
            make(ctx, layout="no_such_layout.yaml")
        node = make(ctx, nodes=10, real_time_factor=0.0)
        probe = Probe(ctx, {})
        ex.add_node(node)
        ex.add_node(probe)
        assert spin_until(ex, lambda: node.tendons.time > 1.0, 30)
        assert call(ex, probe, SetBool, "pause", SetBool.Request(data=True)).success
        answer = call(ex, probe, Trigger, "reset", Trigger.Request())
        assert answer.success and "8 tendons" in answer.message
        assert node.tendons.time == 0.0 and all(s.steps == 0 for s in node.tendons.steppers)
        assert call(ex, probe, SetBool, "pause", SetBool.Request(data=False)).success
        assert spin_until(ex, lambda: node.tendons.time > 0.5, 30)
        # the shared physics is fixed at start-up: no node can change the sea of a running
        # layout
        result = node.set_parameters([Parameter("significant_wave_height", value=12.0)])[0]
        assert not result.successful and "read-only" in result.reason


def test_a_layout_run_is_recorded_with_every_tendons_topics(tmp_path):
    from rosbags.rosbag2 import Reader

    from tlp_tether_sim.nodes.recorder import Recorder

    bag = tmp_path / "layout_bag"
    with ros_context() as (ctx, ex):
        node = make(ctx, nodes=10, real_time_factor=5.0)
        rec = Recorder(context=ctx, parameter_overrides=[
            Parameter("output", value=str(bag)),
            Parameter("layout", value="paper_tendon_mit_nrel_hull_layout.yaml")])
        for n in (node, rec):
            ex.add_node(n)
        stern = f"/{ifc.tendon_topic('stern_1', ifc.VALUES)}"
        assert spin_until(ex, lambda: rec.written.get(stern, 0) > 50
                          and rec.written.get("/platform_pose", 0) > 50, 60)
        node.destroy_node()
        rec.close()
        written = dict(rec.written)
    assert written[stern] > 50 and written["/tendons/summary"] > 50
    with Reader(bag) as reader:
        counts = {c.topic: c.msgcount for c in reader.connections}
    per_tendon = [t for t in ifc.LAYOUT_TOPICS if t.recorded and ifc.TENDON_NAMESPACE in t.name]
    assert sum(t.startswith("/tendon_") for t in counts) == 8 * len(per_tendon)
    assert counts[stern] == written[stern]
    assert counts["/platform_pose"] == written["/platform_pose"]


def test_a_tendon_fails_on_its_service_and_at_its_start_up_time():
    """``failures`` at start-up breaks bow_1 at 0.5 s; ``tendon_stern_1/fail`` breaks stern_1
    at the next step; both publish their released force (0), /diagnostics has them ERROR
    "broken" and the others' peaks since the break; reset makes the layout whole again."""
    topics = {ifc.DIAGNOSTICS: DiagnosticArray,
            ifc.tendon_topic("bow_1", ifc.TENSION): Float64,
            ifc.tendon_topic("bow_1", ifc.UTILISATION): Float64}

    def damaged_reported(which: str):
        for _, m in probe.msgs[ifc.DIAGNOSTICS][-3:]:
            by = {s.hardware_id: s for s in m.status}
            platform, = (s for s in m.status if s.name.endswith(": platform"))
            values = {kv.key: kv.value for kv in platform.values}
            if values.get("damaged_statics") == which:
                return by, values
        return None

    with ros_context() as (ctx, ex):
        with pytest.raises(ParameterError, match="tendon 'bow_9' is not in the layout"):
            make(ctx, failures="bow_9@1")
        node = make(ctx, nodes=10, real_time_factor=0.0, failures="bow_1@0.5",
                    diagnostics_rate=20.0)
        probe = Probe(ctx, topics)
        for n in (node, probe):
            ex.add_node(n)
        assert spin_until(ex, lambda: node.tendons.time > 1.0, 60)
        assert node.tendons.broken["bow_1"][0] == pytest.approx(0.5)
        # without bow_1 the stern pair's static tension falls: its extreme since the break is
        # its least tension (paused while the damaged statics are computed)
        assert call(ex, probe, SetBool, "pause", SetBool.Request(data=True)).success
        assert spin_until(ex, lambda: damaged_reported("without bow_1") is not None, 120)
        by, _ = damaged_reported("without bow_1")
        stern = {kv.key: kv.value for kv in by["stern_2"].values}
        one = damaged_condition(node.layout, ("bow_1",), node.tendons.coupled.kinematics)
        assert one.tensions["stern_2"] < one.intact_tensions["stern_2"]
        assert float(stern["peak_over_damaged_static"]) == pytest.approx(
            float(stern["least_tension_since_break_n"]) / one.tensions["stern_2"], rel=1e-3)
        assert call(ex, probe, SetBool, "pause", SetBool.Request(data=False)).success
        answer = call(ex, probe, Trigger, ifc.tendon_topic("stern_1", ifc.FAIL),
                      Trigger.Request())
        assert answer.success and "stern_1 breaks at the next step" in answer.message
        again = call(ex, probe, Trigger, ifc.tendon_topic("bow_1", ifc.FAIL), Trigger.Request())
        assert not again.success and "broke already, at t = 0.5" in again.message
        assert spin_until(ex, lambda: "stern_1" in node.tendons.broken, 30)
        stamp = node.tendons.time

        def broken_reported():
            for _, m in probe.msgs[ifc.DIAGNOSTICS][-3:]:
                by = {s.hardware_id: s for s in m.status}
                if all(by.get(n) is not None and "broken" in by[n].message
                       for n in ("bow_1", "stern_1")):
                    return by
            return None

        assert spin_until(ex, lambda: broken_reported() is not None
                          and node.tendons.time > stamp + 0.5, 60)
        by = broken_reported()
        assert by["bow_1"].level == DiagnosticStatus.ERROR
        values = {kv.key: kv.value for kv in by["bow_1"].values}
        assert float(values["broken_at_s"]) == pytest.approx(0.5)
        assert float(values["tension_at_break_n"]) > 2e6
        bow_2 = {kv.key: kv.value for kv in by["bow_2"].values}
        assert float(bow_2["peak_over_intact_static"]) > 1.2  # its spoke's twin took the load

        # the damaged statics follow, computed beside the paced steps: those of the layout
        # without both, computed here on their own (paused meanwhile: the diagnostics go on)
        assert call(ex, probe, SetBool, "pause", SetBool.Request(data=True)).success
        assert spin_until(ex, lambda: damaged_reported("without bow_1, stern_1") is not None,
                          120)
        assert call(ex, probe, SetBool, "pause", SetBool.Request(data=False)).success
        by, platform = damaged_reported("without bow_1, stern_1")
        expected = damaged_condition(node.layout, ("bow_1", "stern_1"),
                                     node.tendons.coupled.kinematics)
        assert float(platform["damaged_static_offset_surge_m"]) == pytest.approx(
            expected.offset[0], rel=1e-5)
        assert float(platform["damaged_static_offset_pitch_deg"]) == pytest.approx(
            math.degrees(expected.offset[4]), rel=1e-5)
        assert float(platform["damaged_heave_period_s"]) == pytest.approx(
            expected.periods[2], rel=1e-3)
        bow_2 = {kv.key: kv.value for kv in by["bow_2"].values}
        assert float(bow_2["damaged_static_tension_n"]) == pytest.approx(
            expected.tensions["bow_2"], rel=1e-5)
        assert float(bow_2["peak_over_damaged_static"]) == pytest.approx(
            float(bow_2["peak_tension_since_break_n"]) / expected.tensions["bow_2"], rel=1e-3)
        # the broken tendon publishes its released tension (zero), never a NaN
        assert spin_until(ex, lambda: probe.last(ifc.tendon_topic("bow_1", ifc.TENSION)).data
                          == 0.0, 30)
        assert all(math.isfinite(m.data) for _, m in
                   probe.msgs[ifc.tendon_topic("bow_1", ifc.UTILISATION)])
        assert call(ex, probe, Trigger, "reset", Trigger.Request()).success
        # the node runs on at once (as fast as it can): stern_1's break by the service is gone,
        # bow_1's start-up failure armed again
        assert spin_until(ex, lambda: node.tendons.time > 0.7, 30)
        assert list(node.tendons.broken) == ["bow_1"]
        assert node.tendons.broken["bow_1"][0] == pytest.approx(0.5)
