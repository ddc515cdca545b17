"""Tension laws and the controller node; the closed loop against the model and over ROS."""

import math

import numpy as np
import pytest
from geometry_msgs.msg import Vector3Stamped
from rclpy.parameter import Parameter
from std_msgs.msg import Float64
from std_srvs.srv import SetBool

from tlp_tether_sim.control import (ConstantTension, FeedbackTension, HarmonicTension,
                                    run_law)
from tlp_tether_sim.model import TONNE_FORCE, Stepper, load_preset
from tlp_tether_sim.nodes.controller import Controller
from tlp_tether_sim.nodes.ros_time import from_msg, to_msg
from tlp_tether_sim.nodes.simulator import Simulator

from ros_helpers import Probe, ros_context, spin_until, spin_while_progress

T0 = 1252.5 * TONNE_FORCE  # the paper's sec. 4.1.2


def test_harmonic_law():
    law = HarmonicTension(t0=1e7, amplitude=2e6, omega=6.0)
    t = np.linspace(0, 3, 301)
    got = np.array([law.tension(x) for x in t])
    assert np.allclose(got, 1e7 - 2e6 * np.cos(6.0 * t), rtol=1e-15)


def test_feedback_law_steps_up_and_back_down():
    law = FeedbackTension(t0=1e7, fraction=0.05, period=1.0, max_raise=0.2)
    assert law.tension(0.0, 0.5, 0.1) == pytest.approx(1.05e7)    # moving away: +5 % T0
    assert law.tension(0.5, 0.6, 0.1) == pytest.approx(1.05e7)    # within the period: held
    for k in range(1, 10):
        law.tension(float(k), 0.6, 0.1)
    assert law.current == pytest.approx(1.2e7)                     # capped at (1 + max_raise) T0
    assert law.tension(10.0, 0.6, -0.1) == pytest.approx(1.15e7)  # coming back: -5 % T0
    for k in range(11, 20):
        law.tension(float(k), -0.1, 0.1)
    assert law.current == pytest.approx(1e7)                       # never below T0


def _max_tip(law, p, duration=600.0):
    rec = run_law(Stepper(p), law, duration, control_period=1.0)
    return np.abs(rec.tip_transverse_displacement).max(), np.abs(rec.tip_axial_displacement).max()


def test_feedback_keeps_the_tip_within_a_bound_that_constant_tension_exceeds_model():
    p = load_preset("tether", tension=T0, wave_seed=3)
    v_const, u_const = _max_tip(ConstantTension(T0), p)
    v_fb, u_fb = _max_tip(FeedbackTension(T0, 0.05, t_max=p.tension_max), p)
    bound = 0.85 * v_const
    assert v_fb < bound < v_const
    assert u_fb > u_const  # the paper's trade-off: more axial motion


def _controller(ctx, **params):
    overrides = [Parameter(k, value=v) for k, v in params.items()]
    return Controller(context=ctx, parameter_overrides=overrides)


def test_constant_mode_publishes_t0():
    with ros_context() as (ctx, ex):
        c = _controller(ctx, mode="constant", tension=T0)
        probe = Probe(ctx, {"tension_command": Float64})
        for n in (c, probe):
            ex.add_node(n)
        assert spin_until(ex, lambda: len(probe.msgs["tension_command"]) >= 5, 10)
        assert all(m.data == T0 for _, m in probe.msgs["tension_command"])


def test_harmonic_mode_publishes_t0_minus_s_cos_wt():
    with ros_context() as (ctx, ex):
        c = _controller(ctx, mode="harmonic", tension=T0, amplitude=0.1 * T0, frequency=6.0,
                        rate=100.0)
        probe = Probe(ctx, {"tension_command": Float64})
        for n in (c, probe):
            ex.add_node(n)
        assert spin_until(ex, lambda: len(probe.msgs["tension_command"]) >= 150, 20)
        wall = np.array([w for w, _ in probe.msgs["tension_command"]])
        values = np.array([m.data for _, m in probe.msgs["tension_command"]])
        assert values.max() == pytest.approx(1.1 * T0, rel=5e-3)
        assert values.min() == pytest.approx(0.9 * T0, rel=5e-3)
        assert values[0] == pytest.approx(0.9 * T0, rel=1e-9)          # cos(0) = 1 at start
        # the law's frequency: fit of T0 - S cos(w t + phi) by zero crossings of the wall record
        centred = values - T0
        crossings = np.sum(np.diff(np.sign(centred)) != 0)
        expected = 2 * 6.0 / (2 * math.pi) * (wall[-1] - wall[0])
        assert crossings == pytest.approx(expected, abs=2)


def test_feedback_mode_reacts_to_tip_displacement():
    with ros_context() as (ctx, ex):
        c = _controller(ctx, mode="feedback", tension=T0, feedback_period=0.0, rate=20.0)
        probe = Probe(ctx, {"tension_command": Float64})
        pub = probe.create_publisher(Vector3Stamped, "tip_displacement", 10)
        for n in (c, probe):
            ex.add_node(n)

        def send(t, v):
            m = Vector3Stamped()
            m.header.stamp = to_msg(t)
            m.vector.x = v
            pub.publish(m)

        # both ends matched before the first sample (a volatile sample sent earlier is lost)
        assert spin_until(ex, lambda: pub.get_subscription_count() > 0
                          and probe.count_publishers("tension_command") > 0, 30)
        send(0.0, 0.1)
        send(0.1, 0.2)  # growing away from the vertical
        assert spin_until(ex, lambda: probe.msgs["tension_command"]
                          and probe.last("tension_command").data > 1.2 * T0, 10)
        send(0.2, 0.1)  # coming back
        assert spin_until(ex, lambda: probe.last("tension_command").data == T0, 10)
        # a bad live value is refused, the old stays
        assert not c.set_parameters([Parameter("mode", value="bogus")])[0].successful
        assert c.get_parameter("mode").value == "feedback"


#: How far [steps] the simulator may run ahead of the messages this process has taken before
#: the test holds it: the controller's tip queue (depth 10) and the probe's lose nothing.
LEAD = 8


def _spin_keeping_up(ex, sim, taken, until, stall: float) -> bool:
    """Spin until ``until()``, holding ``sim`` (its pause) while it is more than :data:`LEAD`
    steps ahead of ``taken()``, the stamp of the last tip taken [s]; False when neither the
    simulation nor the messages taken advanced for ``stall`` (times the scale) wall seconds.

    Back-pressure, not a deep queue: the simulator paces itself in its own thread, and on a
    loaded machine this process's executor (the controller, its /clock and the probe, three
    callbacks a step) falls behind it without bound. Fast DDS keeps at most 5000 unread
    samples of a topic whatever the depth asked (its default resource limit): past that the
    reader stops receiving for good and the drain below waited for messages that never came.
    """
    lead = LEAD * sim.params.time_step

    def hold(on: bool) -> None:
        if sim.paused != on:
            sim._on_pause(SetBool.Request(data=on), SetBool.Response())

    try:
        while not until():
            before = (sim.stepper.time, taken())
            if not spin_until(ex, lambda: until() or taken() > before[1] or (
                    not sim.paused and sim.stepper.time > before[0]), stall):
                return False
            hold(sim.stepper.time - taken() > lead)
        return True
    finally:
        hold(False)


def test_closed_loop_over_ros_on_sim_time():
    """Feedback beats constant tension over ROS too: simulator on /clock, controller on sim
    time."""
    # 60 s: both peaks fall near 20 s (seed 3; offline: constant 1.795 m at 20.4 s, feedback
    # 1.428 m at 19.9 s, ratio 0.80, as over 240 s: 0.80), so the bounds below judge the same
    # transient at a quarter of the ROS traffic
    duration = 60.0
    RTF = 10.0  # noqa: N806  (the rate it keeps when this process keeps up; held when not)
    results = {}
    for mode in ("constant", "feedback"):
        with ros_context() as (ctx, ex):
            sim = Simulator(context=ctx, parameter_overrides=[
                Parameter("real_time_factor", value=RTF), Parameter("publish_clock", value=True),
                Parameter("tension", value=T0), Parameter("wave_seed", value=3)])
            ctl = _controller(ctx, mode=mode, tension=T0, use_sim_time=True)
            for n in (sim, ctl):
                ex.add_node(n)
            peak, last, stamps = [0.0], [0.0], []

            def on_tip(m):
                peak[0] = max(peak[0], abs(m.vector.x))
                last[0] = from_msg(m.header.stamp)
                stamps.append(last[0])

            probe = Probe(ctx, {})
            probe.create_subscription(Vector3Stamped, "tip_displacement", on_tip, 1000)
            ex.add_node(probe)
            assert _spin_keeping_up(ex, sim, lambda: last[0],
                                    lambda: sim.stepper.time >= duration, 30), sim.stepper.time
            with sim._lock:  # then drain: every message up to the last step is judged
                sim.paused = True
            assert spin_while_progress(ex, lambda: last[0] >= sim.stepper.time - 1e-6,
                                       lambda: last[0], 30), (mode, last[0])
            # every step's tip once, in order: none lost to a full queue
            dt = sim.params.time_step
            assert np.allclose(np.diff(stamps), dt, rtol=1e-6), mode
            results[mode] = (peak[0], sim.stepper.tension)
    offline_const, _ = _max_tip(ConstantTension(T0),
                                load_preset("tether", tension=T0, wave_seed=3),
                                duration)
    # constant tension over ROS is the model's own run
    assert results["constant"][0] == pytest.approx(offline_const, rel=0.02)
    assert results["feedback"][0] < 0.9 * results["constant"][0]


def test_controller_refuses_crossed_limits_at_start_up_and_live():
    from tlp_tether_sim.model import ParameterError

    with ros_context() as (ctx, ex):
        with pytest.raises(ParameterError, match="must not exceed"):
            _controller(ctx, tension_min=3.0e7, tension_max=2.0e7, tension=2.5e7)
        ctl = _controller(ctx)
        ex.add_node(ctl)
        # the limits are fixed at start-up; T0 must stay within them
        assert not ctl.set_parameters([Parameter("tension_min", value=1.0e9)])[0].successful
        result = ctl.set_parameters([Parameter("tension", value=1.0e9)])[0]
        assert not result.successful and "outside" in result.reason
        assert ctl.get_parameter("tension").value == load_preset("tether").tension


def test_harmonic_law_starts_from_the_equilibrium_at_its_first_value():
    from tlp_tether_sim.model import Beam, static_equilibrium

    p = load_preset("tether", significant_wave_height=0.0)
    law = HarmonicTension(p.tension, 3.0e6, 6.0)
    s = Stepper(p)
    rec = run_law(s, law, 10.0)
    # no start-up step: the first tension is T0 - S, and the run started at rest under it
    assert rec.tension[0] == pytest.approx(p.tension - 3.0e6, rel=1e-12)
    b = Beam.from_parameters(p)
    k = 1.0e6 / (static_equilibrium(b, p.tension + 1e6)[-2] - static_equilibrium(b, p.tension)[-2])
    quasi_static = static_equilibrium(b, p.tension)[-2] + (rec.tension - p.tension) / k
    ringing = np.abs(rec.tip_axial_displacement - quasi_static).max() / (3.0e6 / k)
    # what is left is the dynamic amplification at 6/28 of the first axial mode (measured
    # 0.117); the start from T0 rang at 1.07 S/k
    assert ringing < 0.15


def test_one_tension_law_table_for_the_controller_the_cli_and_the_params_files():
    from tlp_tether_sim.control.laws import LAW_PARAMETERS, make_law
    from tlp_tether_sim.model.node_parameters import node_parameters

    table = node_parameters("controller")
    assert {lp.name for lp in LAW_PARAMETERS} <= set(table)
    for lp in LAW_PARAMETERS:
        spec = table[lp.name]
        assert (lp.default, lp.unit, lp.low, lp.high) == (spec.default, spec.unit, spec.low,
                                                          spec.high)
    with ros_context() as (ctx, _):
        ctl = _controller(ctx)
        for lp in LAW_PARAMETERS:
            assert ctl.get_parameter(lp.name).value == lp.default
            rng = ctl.describe_parameter(lp.name).floating_point_range[0]
            assert (rng.from_value, rng.to_value) == (lp.low, lp.high)
        ctl.destroy_node()
    with pytest.raises(ValueError, match="unknown tension-law parameter"):
        make_law("feedback", t0=1.0, treshold=2.0)


def test_cli_feedback_law_takes_every_parameter(tmp_path):
    import json

    from tlp_tether_sim.cli import main

    def tensions(*extra):  # the command's own entry, in this process (test_cli starts it whole)
        out = tmp_path / "fb.csv"
        assert main(["simulate", "--duration", "30", "--out", str(out), "--overwrite",
                     "--mode", "feedback", *extra]) == 0
        rows = np.loadtxt(out, delimiter=",", skiprows=1)
        return rows[:, 6], json.loads(out.with_suffix(".json").read_text())

    t_default, _ = tensions()
    assert t_default.max() > 1.03 * t_default[0]  # the feedback raises the tension
    # a dead band wider than any tip motion: the law never raises (the CLI dropped it before)
    t_band, _ = tensions("--threshold", "100")
    assert np.all(t_band == t_band[0])
    t_cap, _ = tensions("--max-raise", "0.05", "--feedback-period", "0.5")
    assert t_cap.max() <= 1.05 * t_cap[0] * (1 + 1e-12)
