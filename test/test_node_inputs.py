"""What an outside node or a careless user can send a simulator node: frames, parameter
requests, the cold start's announcement, and /diagnostics ahead of an above-yield value."""

import math

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticStatus
from rcl_interfaces.srv import SetParameters, SetParametersAtomically
from rclpy.parameter import Parameter

from tlp_tether_sim import interface as ifc
from tlp_tether_sim.model import ParameterError
from tlp_tether_sim.model.kernels import DRIVE_PITCH, DRIVE_ROLL
from tlp_tether_sim.nodes.paced import MAX_PARAMETER_VALUES
from tlp_tether_sim.nodes.simulator import Simulator

from ros_helpers import ros_context


def make_sim(context, **params):
    return Simulator(context=context,
                     parameter_overrides=[Parameter(k, value=v) for k, v in params.items()])


class Spy:
    """Stands for a publisher: records (name, message) in a shared list."""

    def __init__(self, name: str, log: list) -> None:
        self.name, self.log = name, log

    def publish(self, msg) -> None:
        self.log.append((self.name, msg))


@pytest.mark.parametrize("frame", ["", "/tether_anchor", "a frame"])
def test_a_frame_id_no_tool_can_place_is_refused_at_start(frame):
    with ros_context() as (ctx, _):
        with pytest.raises(ParameterError, match="parameter 'frame_id'"):
            make_sim(ctx, frame_id=frame)


def test_the_layout_node_refuses_an_empty_frame_id_too():
    from tlp_tether_sim.nodes.layout_simulator import LayoutSimulator

    with ros_context() as (ctx, _):
        with pytest.raises(ParameterError, match="parameter 'frame_id' = ''"):
            LayoutSimulator(context=ctx, parameter_overrides=[
                Parameter("frame_id", value=""), Parameter("nodes", value=8)])


def test_a_cold_numba_cache_is_announced_before_the_model_is_built(monkeypatch, capfd):
    from tlp_tether_sim.nodes import paced

    monkeypatch.setattr(paced, "cold", lambda: True)
    with ros_context() as (ctx, _):
        make_sim(ctx)
    assert "compiling the numba kernels for this install" in capfd.readouterr().err


def test_diagnostics_error_goes_out_before_the_first_above_yield_value():
    # yield at 150 MPa: the tether's 170 MPa at rest is above it from the first step. The
    # ERROR went out at the 1 Hz diagnostics only, after up to 50 values above yield
    with ros_context() as (ctx, _):
        sim = make_sim(ctx, yield_stress=1.5e8)
        log = []
        sim.stamped.scalars[ifc.STRESS_TOTAL] = Spy("stress", log)
        sim.pub_diag = Spy("diagnostics", log)
        for _ in range(60):
            assert sim._step_once()
    names = [name for name, _ in log]
    assert "diagnostics" in names and names.index("diagnostics") < names.index("stress")
    first = log[names.index("diagnostics")][1].status[0]
    assert first.level == DiagnosticStatus.ERROR and "above the yield stress" in first.message
    assert names.count("diagnostics") == 1  # once, not at every step


def _request(kind, values):
    request = kind.Request()
    request.parameters = [Parameter("significant_wave_height", value=v).to_parameter_msg()
                          for v in values]
    return request


def _callback(sim, suffix):
    return next(s.callback for s in sim.services if s.srv_name.endswith(suffix))


def test_many_values_in_one_request_rebuild_the_sea_once_before_the_next_step(monkeypatch):
    with ros_context() as (ctx, _):
        sim = make_sim(ctx)
        updates = []
        real = sim.stepper.update
        monkeypatch.setattr(sim.stepper, "update",
                            lambda **changes: updates.append(changes) or real(**changes))
        values = [1.0 + 0.01 * k for k in range(MAX_PARAMETER_VALUES)]
        response = _callback(sim, "/set_parameters")(_request(SetParameters, values),
                                                     SetParameters.Response())
        assert all(r.successful for r in response.results)
        assert updates == []  # validated and recorded, the sea not rebuilt yet
        assert sim._step_once()
        assert updates == [{"significant_wave_height": values[-1]}]
        assert sim.stepper.params.significant_wave_height == values[-1]


@pytest.mark.parametrize("kind, suffix", [(SetParameters, "/set_parameters"),
                                          (SetParametersAtomically,
                                           "/set_parameters_atomically")])
def test_a_request_of_too_many_values_is_refused_whole(kind, suffix):
    with ros_context() as (ctx, _):
        sim = make_sim(ctx)
        before = sim.params.significant_wave_height
        response = _callback(sim, suffix)(_request(kind, [3.0] * 500), kind.Response())
        results = response.results if hasattr(response, "results") else [response.result]
        assert not any(r.successful for r in results)
        assert f"500 values in one request: at most {MAX_PARAMETER_VALUES}" in results[0].reason
        assert sim.params.significant_wave_height == before




# ---- platform_motion: a guarded command ---------------------------------------------------
def motion_sim(ctx, **params):
    """tlp_tendon driven by platform_motion, on a node clock the test sets (sim time)."""
    base = dict(preset="tlp_tendon", motion_source="topic", use_sim_time=True,
                significant_wave_height=0.0, current_speed=0.0)
    return make_sim(ctx, **{**base, **params})


def pose(t: float, heave: float = 0.0, pitch_quaternion=(0.0, 0.0, 0.0, 1.0)):
    from geometry_msgs.msg import PoseStamped

    from tlp_tether_sim.nodes.ros_time import to_msg

    msg = PoseStamped()
    msg.header.stamp = to_msg(t)
    msg.pose.position.z = heave
    o = msg.pose.orientation
    o.x, o.y, o.z, o.w = pitch_quaternion
    return msg


def set_clock(sim, t: float) -> None:
    from rclpy.time import Time

    sim.get_clock().set_ros_time_override(Time(nanoseconds=int(round(t * 1e9))))


def test_a_non_finite_orientation_is_refused_not_read_as_90_degrees_of_pitch():
    with ros_context() as (ctx, _):
        sim = motion_sim(ctx)
        set_clock(sim, 1.0)
        sim._on_motion(pose(1.0, pitch_quaternion=(0.0, math.nan, 0.0, 1.0)))
        sim._on_motion(pose(1.0, pitch_quaternion=(0.0, 0.0, 0.0, 0.0)))  # not a rotation
        assert sim.refused_motion_samples == 2 and sim.sampled.last_time is None
        assert "unit quaternion" in sim._motion_refusal
        sim._on_motion(pose(1.0))
        assert sim.refused_motion_samples == 2 and sim.sampled.last_time == 1.0


def test_a_sample_stamped_an_hour_ahead_is_refused_and_blocks_no_later_one():
    with ros_context() as (ctx, _):
        sim = motion_sim(ctx)
        set_clock(sim, 10.0)
        sim._on_motion(pose(10.0 + 3600.0, heave=0.01))
        assert sim.refused_motion_samples == 1 and "from the node's clock" in sim._motion_refusal
        for t in (10.0, 10.02, 10.04):
            set_clock(sim, t)
            sim._on_motion(pose(t))
        assert sim.refused_motion_samples == 1 and sim.sampled.last_time == 10.04


def test_a_half_metre_heave_step_on_platform_motion_stays_below_the_utilisation_trip():
    # EA/L = 74 MN/m: 0.5 m of heave is 37 MN on a 3.9 MN pretension; with the speed limit
    # alone it reached 1.12-1.39 x yield. The tendon's own guard now decides how far the
    # connector may go, as for a tension command
    with ros_context() as (ctx, _):
        sim = motion_sim(ctx)
        dt, peak = sim.params.time_step, 0.0
        for _ in range(int(round(10.0 / dt))):
            t = sim.stepper.time
            set_clock(sim, t)
            sim._on_motion(pose(t, heave=0.5 if t >= 2.0 else 0.0))
            assert sim._step_once()
            peak = max(peak, sim._utilisation)
        assert sim.refused_motion_samples == 0
        assert sim.motion_guard.limited > 0
        assert peak < sim.params.utilisation_trip
        assert 0.0 < sim.stepper.drive[4] < 0.5  # the heave it let through [m]


# ---- platform_motion in 3-D: sway, roll and yaw ----------------------------------------------
def quaternion(roll: float = 0.0, pitch: float = 0.0, yaw: float = 0.0):
    """(x, y, z, w) of R = Rz(yaw) Ry(pitch) Rx(roll) (REP-103 roll-pitch-yaw)."""
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return (sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy, cr * cp * cy + sr * sp * sy)


def drive_poses(sim, seconds: float, pose_at) -> None:
    """Step ``sim`` for ``seconds`` of sim time, one sample per step from ``pose_at(t)`` ->
    ((x, y, z), quaternion), stamped at the step's sim time."""
    for _ in range(int(round(seconds / sim.params.time_step))):
        t = sim.stepper.time
        set_clock(sim, t)
        msg = pose(t)
        (msg.pose.position.x, msg.pose.position.y, msg.pose.position.z), q = pose_at(t)
        o = msg.pose.orientation
        o.x, o.y, o.z, o.w = q
        sim._on_motion(msg)
        assert sim._step_once(), sim.stepper.message


def test_motion_out_of_plane_builds_a_3d_tendon_at_start_up_and_refuses_what_cannot_take_it():
    with ros_context() as (ctx, _):
        assert motion_sim(ctx).stepper.dims == 2  # auto, nothing out of the plane: planar
        assert motion_sim(ctx, motion_out_of_plane=True).stepper.dims == 3
        with pytest.raises(ParameterError, match="'motion_out_of_plane' = True.*'planar'"):
            motion_sim(ctx, motion_out_of_plane=True, tendon_model="planar")
        with pytest.raises(ParameterError, match="'motion_out_of_plane' = True needs top_"):
            make_sim(ctx, preset="tlp_tendon", top_boundary="force", motion_out_of_plane=True)


def test_a_pose_with_sway_moves_the_tips_y_as_the_same_surge_moves_its_x():
    # the round tendon and its isotropic joints: a sway of the connector on the tendon in 3-D
    # does in y what the same surge does in x on the planar one (the 3-D kernels hold v and w
    # in other places of the band: rounding apart)
    offset = 0.5  # [m], from t = 0.2 s: ramped at motion_speed_limit (5 m/s)
    out = {}
    with ros_context() as (ctx, _):
        for kind, position, flags in (("sway", (0.0, offset, 0.0), {"motion_out_of_plane": True}),
                                      ("surge", (offset, 0.0, 0.0), {})):
            sim = motion_sim(ctx, **flags)
            neutral = sim.stepper.tip.transverse
            drive_poses(sim, 4.0, lambda t: (position if t >= 0.2 else (0.0, 0.0, 0.0),
                                             quaternion()))
            assert sim.refused_motion_samples == 0 and sim.limiter.limited > 0
            log = []
            sim.pub_tip, sim.pub_top_force = Spy("tip", log), Spy("force", log)
            sim._publish()
            out[kind] = dict(log), neutral, sim.stepper.tension
    (sway, neutral_3d, tension_3d), (surge, neutral, tension) = out["sway"], out["surge"]
    assert sway["tip"].vector.y == pytest.approx(offset, abs=1e-12)
    assert sway["tip"].vector.x == neutral_3d  # the in-plane top did not move
    assert surge["tip"].vector.x - neutral == pytest.approx(offset, abs=1e-12)
    assert sway["tip"].vector.z == pytest.approx(surge["tip"].vector.z, abs=1e-12)
    lateral = surge["force"].vector.x
    assert lateral < 0.0  # the tendon pulls the platform back towards its anchor
    assert sway["force"].vector.y == pytest.approx(lateral, rel=1e-9)
    assert abs(sway["force"].vector.x) <= 1e-9 * abs(lateral)
    assert tension_3d == pytest.approx(tension, rel=1e-12)


def test_a_yaw_and_roll_pose_is_taken_as_the_tilt_of_the_connector_and_bounded():
    with ros_context() as (ctx, _):
        sim = motion_sim(ctx, motion_out_of_plane=True)
        dt, rate = sim.params.time_step, sim.limiter.pitch_rate
        # 0.08 rad of pitch under 90 deg of yaw tilts the axis towards +y: a roll of -0.08 rad
        q = quaternion(pitch=0.08, yaw=math.pi / 2)
        rolls = []

        def at(t):
            rolls.append(sim.stepper.drive[DRIVE_ROLL])
            return (0.0, 0.0, 0.0), q
        drive_poses(sim, 1.0, at)
        assert sim.refused_motion_samples == 0
        d = sim.stepper.drive
        assert d[DRIVE_ROLL] == pytest.approx(-0.08, abs=1e-12)
        assert abs(d[DRIVE_PITCH]) < 1e-12
        assert np.max(np.abs(np.diff(rolls))) <= rate * dt * (1 + 1e-12)  # the roll rate limit
        assert sim._utilisation < sim.params.utilisation_trip
        # a roll beyond the small-slope range: refused, in one line naming it and the range
        set_clock(sim, sim.stepper.time)
        msg = pose(sim.stepper.time, pitch_quaternion=quaternion(roll=0.6))
        sim._on_motion(msg)
        assert sim.refused_motion_samples == 1
        assert "roll 0.6 rad is outside [-0.5, 0.5] rad" in sim._motion_refusal
        assert "\n" not in sim._motion_refusal


def test_bad_poses_are_refused_in_one_line_each_and_counted_on_diagnostics():
    with ros_context() as (ctx, _):
        sim = motion_sim(ctx)  # planar: sway and roll cannot be taken, yaw alone can
        log = []
        sim.pub_diag = Spy("diagnostics", log)
        set_clock(sim, 1.0)
        reasons = []
        for position, q in (((0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 2.0)),     # not a rotation
                            ((0.0, 0.0, 0.0), (0.1, 0.0, 0.0, math.inf)),
                            ((0.0, 0.1, 0.0), quaternion()),              # sway: out of plane
                            ((0.0, 0.0, 0.0), quaternion(roll=0.01)),
                            ((300.0, 0.0, 0.0), quaternion())):           # beyond 200 m
            msg = pose(1.0)
            msg.pose.position.x, msg.pose.position.y, msg.pose.position.z = position
            o = msg.pose.orientation
            o.x, o.y, o.z, o.w = q
            sim._on_motion(msg)
            reasons.append(sim._motion_refusal)
        assert sim.refused_motion_samples == 5 and sim.sampled.last_time is None
        assert "length 2, not a unit quaternion" in reasons[0] and "not finite" in reasons[1]
        assert "sway 0.1 m" in reasons[2] and "motion_out_of_plane" in reasons[2]
        assert "roll 0.01 rad" in reasons[3]
        assert "surge 300 m is outside [-200, 200] m" in reasons[4]
        assert all("\n" not in r for r in reasons)
        sim._on_motion(pose(1.0, pitch_quaternion=quaternion(yaw=1.0)))  # no tilt: taken
        assert sim.refused_motion_samples == 5 and sim.sampled.last_time == 1.0
        sim._diagnostics()
        values = {kv.key: kv.value for kv in log[-1][1].status[0].values}
        assert values["refused_motion_samples"] == "5"
        assert values["last_refused_motion_sample"] == reasons[-1]
        assert values["tendon_model"] == "planar"


# ---- no silent clipping --------------------------------------------------------------------
def test_a_command_the_stress_guard_will_cut_is_reported_once_with_the_tension_it_allows(capfd):
    from std_msgs.msg import Float64

    with ros_context() as (ctx, _):
        sim = make_sim(ctx)
        for value in (4.5e7, 4.6e7, 1.6e7, 4.5e7):  # cut, still cut, passed, cut again
            sim._take_command(Float64(data=value))
    said = [line for line in capfd.readouterr().err.splitlines() if "stress guard" in line]
    assert len(said) == 2, said
    allowed = float(said[0].split("below about ")[1].split(" N")[0])
    assert 1.6e7 < allowed < 4.5e7  # the quasi-static tension at the trip, named


def test_the_controller_says_what_the_slew_limit_leaves_of_a_harmonic_law(capfd):
    from tlp_tether_sim.control.laws import slew_limited_amplitude
    from tlp_tether_sim.nodes.controller import Controller

    # the README's line used to be 2 MN at 6 rad/s: 12 MN/s against the 1 MN/s slew limit
    with ros_context() as (ctx, _):
        node = Controller(context=ctx, parameter_overrides=[
            Parameter("mode", value="harmonic"), Parameter("amplitude", value=2.0e6),
            Parameter("frequency", value=6.0)])
        node.set_parameters([Parameter("amplitude", value=2.0e6)])  # the same: said once
        node.set_parameters([Parameter("amplitude", value=1.5e5)])  # 0.9 MN/s: nothing cut
    err = capfd.readouterr().err
    assert err.count("above the slew limit") == 1
    reach = slew_limited_amplitude(2.0e6, 6.0, 1.0e6)
    assert reach == pytest.approx(math.pi * 1.0e6 / (2 * 6.0), rel=0.01)  # a triangle wave
    assert f"about +/-{reach:.3g} N (13 %)" in err


# ---- shutdown ----------------------------------------------------------------------------
def test_a_sigint_during_the_executors_wait_set_is_a_clean_shutdown(monkeypatch, tmp_path):
    # the race seen after SIGINT: rclpy's handler shut the context down while the executor
    # built its wait set, and the recorder exited 1 with "RCLError: failed to initialize wait
    # set"; played here by a spin that does exactly that
    import rclpy
    from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy

    from tlp_tether_sim.nodes import spin as spin_module
    from tlp_tether_sim.nodes.recorder import Recorder

    closed = []

    def racing_spin(node, *args, **kwargs):
        rclpy.try_shutdown(context=node.context)
        raise _rclpy.RCLError("failed to initialize wait set")

    def factory():
        node = Recorder(parameter_overrides=[Parameter("output", value=str(tmp_path / "bag"))])
        real = node.close
        node.close = lambda: closed.append(True) or real()
        return node

    monkeypatch.setattr(spin_module.rclpy, "spin", racing_spin)
    assert spin_module.spin_node(factory, [], name="recorder") == 0
    assert closed == [True] and (tmp_path / "bag" / "metadata.yaml").is_file()


# ---- frames ------------------------------------------------------------------------------
def test_every_tendon_of_a_layout_is_drawn_in_a_frame_at_its_own_anchor():
    from tlp_tether_sim.nodes.layout_simulator import LayoutSimulator, tendon_frame

    with ros_context() as (ctx, _):
        node = LayoutSimulator(context=ctx, parameter_overrides=[
            Parameter("layout", value="paper_tendon_mit_nrel_hull_layout.yaml"),
            Parameter("nodes", value=8)])
        frames = [out.msg_tip.header.frame_id for out in node.outputs]
        assert frames == [tendon_frame("tether_anchor", n) for n in node.layout.names]
        assert len(set(frames)) == len(frames)
        node._publish_shapes(0.0)
        assert [out.shape_msg.header.frame_id for out in node.outputs] == frames


def test_the_anchor_frames_are_on_tf_static_where_tf2_msgs_is_installed():
    pytest.importorskip("tf2_msgs.msg")  # a ROS 2 install; the PyPI wheels have no tf2_msgs
    from rclpy.qos import DurabilityPolicy, QoSProfile
    from tf2_msgs.msg import TFMessage

    from tlp_tether_sim.nodes.layout_simulator import LayoutSimulator, tendon_frame

    from ros_helpers import Probe, spin_until

    with ros_context() as (ctx, ex):
        node = LayoutSimulator(context=ctx, parameter_overrides=[
            Parameter("layout", value="paper_tendon_mit_nrel_hull_layout.yaml"),
            Parameter("nodes", value=8)])
        probe = Probe(ctx, {})
        got = []
        probe.create_subscription(TFMessage, "/tf_static", got.append, QoSProfile(
            depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL))  # latched: after the fact
        ex.add_node(probe)
        assert spin_until(ex, lambda: got, 30)
        by_child = {t.child_frame_id: t for t in got[0].transforms}
        for tendon in node.layout.tendons:
            tf = by_child[tendon_frame("tether_anchor", tendon.name)]
            assert tf.header.frame_id == "tether_anchor"
            assert (tf.transform.translation.x, tf.transform.translation.y) == (tendon.x,
                                                                              tendon.y)
