"""The simulator node in-process: topics, commands, services, parameters, namespaces, pacing."""

import math

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import Vector3Stamped
from nav_msgs.msg import Path
from rclpy.parameter import Parameter
from std_msgs.msg import Float64
from std_srvs.srv import SetBool, Trigger

from tlp_tether_sim.model import Beam, static_equilibrium
from tlp_tether_sim.nodes.ros_time import from_msg
from tlp_tether_sim.nodes.simulator import Simulator

from ros_helpers import Probe, call, ros_context, spin_for, spin_until

TOPICS = {"tip_displacement": Vector3Stamped, "stress/total": Float64, "stress/bending": Float64,
          "stress/axial": Float64, "tension": Float64, "wave_elevation": Float64,
          "tether_shape": Path, "/diagnostics": DiagnosticArray}


def make_sim(context, namespace="", **params):
    overrides = [Parameter(k, value=v) for k, v in params.items()]
    return Simulator(context=context, namespace=namespace, parameter_overrides=overrides)


def diag_values(msg):
    st = msg.status[0]
    return st.level, st.message, {kv.key: kv.value for kv in st.values}


def test_publishes_stamped_outputs_that_advance_in_sim_time():
    with ros_context() as (ctx, ex):
        sim = make_sim(ctx, real_time_factor=0.0)
        probe = Probe(ctx, TOPICS)
        for n in (sim, probe):
            ex.add_node(n)
        assert spin_until(ex, lambda: len(probe.msgs["tip_displacement"]) > 50
                          and probe.msgs["tether_shape"] and probe.msgs["/diagnostics"], 30)
        tips = [m for _, m in probe.msgs["tip_displacement"]]
        stamps = np.array([from_msg(m.header.stamp) for m in tips])
        assert np.all(np.diff(stamps) > 0)
        assert tips[0].header.frame_id == "tether_anchor"
        p = sim.params
        # static stretch at the pretension, z = u(L) (REP-103: z up)
        u0 = static_equilibrium(Beam.from_parameters(p), p.tension)[-2]
        assert tips[0].vector.z == pytest.approx(u0, rel=0.02)
        assert all(math.isfinite(m.vector.x) for m in tips)
        assert probe.last("tension").data == pytest.approx(p.tension)
        total, axial = probe.last("stress/total").data, probe.last("stress/axial").data
        assert total >= abs(axial) > 0.5 * p.tension / p.area
        shape = probe.last("tether_shape")
        assert len(shape.poses) == p.nodes + 1
        assert shape.poses[-1].pose.position.z == pytest.approx(p.length, rel=0.01)
        _, _, values = diag_values(probe.last("/diagnostics"))
        assert float(values["achieved_real_time_factor"]) > 0


def test_tension_command_changes_tension_and_static_stretch():
    with ros_context() as (ctx, ex):
        # paced (not as fast as possible) so that every message is delivered in order
        sim = make_sim(ctx, real_time_factor=20.0, significant_wave_height=0.0)
        probe = Probe(ctx, TOPICS)
        pub = probe.create_publisher(Float64, "tension_command", 10)
        for n in (sim, probe):
            ex.add_node(n)
        # 1.4 T0: utilisation 0.85, below the guard's trip (2 T0 would be 1.17: held back)
        t1 = 1.4 * sim.params.tension
        assert spin_until(ex, lambda: probe.msgs["tension"], 20)
        pub.publish(Float64(data=t1))
        assert spin_until(ex, lambda: probe.last("tension").data == t1, 20)
        t_switch = from_msg(probe.last("tip_displacement").header.stamp)
        # the step rings the undamped axial mode (~4.5 Hz, +-0.2 m): average 30 s of it
        assert spin_until(ex, lambda: from_msg(probe.last("tip_displacement").header.stamp)
                          > t_switch + 40.0, 60)
        recent = [m.vector.z for _, m in probe.msgs["tip_displacement"]
                  if from_msg(m.header.stamp) > t_switch + 10.0]
        assert len(recent) > 1000
        expected = static_equilibrium(Beam.from_parameters(sim.params), t1)[-2]
        assert np.mean(recent) == pytest.approx(expected, rel=0.01)
        assert sim.stepper.tension == t1


@pytest.mark.parametrize("bad", [math.nan, math.inf, -1.0, 1.0e12])
def test_bad_commands_are_refused_and_the_simulation_goes_on(bad):
    with ros_context() as (ctx, ex):
        sim = make_sim(ctx, real_time_factor=0.0)
        probe = Probe(ctx, TOPICS)
        pub = probe.create_publisher(Float64, "tension_command", 10)
        for n in (sim, probe):
            ex.add_node(n)
        t0 = sim.params.tension
        assert spin_until(ex, lambda: probe.msgs["tension"], 20)
        pub.publish(Float64(data=bad))
        assert spin_until(ex, lambda: sim.refused_commands == 1, 10)
        count = len(probe.msgs["tip_displacement"])
        assert spin_until(ex, lambda: len(probe.msgs["tip_displacement"]) > count + 20, 10)
        assert probe.last("tension").data == t0
        assert sim.stepper.status == "running"


def test_pause_and_reset_services():
    with ros_context() as (ctx, ex):
        sim = make_sim(ctx, real_time_factor=20.0)  # paced: every message arrives
        probe = Probe(ctx, TOPICS)
        for n in (sim, probe):
            ex.add_node(n)
        assert spin_until(ex, lambda: sim.stepper.time > 5.0, 20)
        res = call(ex, probe, SetBool, "pause", SetBool.Request(data=True))
        assert res.success
        spin_for(ex, 0.1)
        frozen = sim.stepper.time
        spin_for(ex, 0.5)
        assert sim.stepper.time == frozen
        assert call(ex, probe, SetBool, "pause", SetBool.Request(data=False)).success
        assert spin_until(ex, lambda: sim.stepper.time > frozen + 1.0, 10)
        before = {from_msg(m.header.stamp): m.vector.x for _, m in probe.msgs["tip_displacement"]}
        res = call(ex, probe, Trigger, "reset", Trigger.Request())
        assert res.success and "seed" in res.message
        assert sim.stepper.time < frozen
        count = len(probe.msgs["tip_displacement"])

        def repeated():
            return [(before[t], m.vector.x) for _, m in probe.msgs["tip_displacement"][count:]
                    if (t := from_msg(m.header.stamp)) in before and t < 1.0]

        # same seed: the restarted run repeats the first run, step for step
        assert spin_until(ex, lambda: len(repeated()) > 5, 10)
        assert all(a == b for a, b in repeated())


def test_refused_parameter_change_keeps_the_old_value():
    with ros_context() as (ctx, ex):
        sim = make_sim(ctx, real_time_factor=0.0)
        ex.add_node(sim)
        results = sim.set_parameters([Parameter("nodes", value=30)])
        assert not results[0].successful and "read-only" in results[0].reason.lower()
        assert sim.get_parameter("nodes").value == 120 and sim.stepper.params.nodes == 120
        results = sim.set_parameters([Parameter("significant_wave_height", value=-2.0)])
        assert not results[0].successful
        assert sim.stepper.params.significant_wave_height == 15.0
        results = sim.set_parameters([Parameter("tension", value=1.0e12)])
        assert not results[0].successful and "tension" in results[0].reason
        assert sim.command == sim.params.tension
        results = sim.set_parameters([Parameter("significant_wave_height", value="high")])
        assert not results[0].successful and "significant_wave_height" in results[0].reason
        # a live change that is safe takes effect (an integer is a number too)
        results = sim.set_parameters([Parameter("significant_wave_height", value=9)])
        assert results[0].successful
        # given to the stepper before its next step (one sea for all the changes until then)
        assert spin_until(ex, lambda: sim.stepper.params.significant_wave_height == 9.0, 30)
        assert sim.stepper.waves.significant_wave_height == 9.0


def test_bad_parameter_at_start_up_is_refused_with_the_reason():
    from tlp_tether_sim.model import ParameterError

    with ros_context() as (ctx, _):
        with pytest.raises(ParameterError, match="inner_diameter"):
            make_sim(ctx, inner_diameter=2.0)
        with pytest.raises(Exception, match="nodes"):
            make_sim(ctx, nodes=2)


def test_two_namespaces_do_not_hear_each_other():
    with ros_context() as (ctx, ex):
        a = make_sim(ctx, namespace="a", real_time_factor=0.0)
        b = make_sim(ctx, namespace="b", real_time_factor=0.0)
        probe = Probe(ctx, {"/a/tension": Float64, "/b/tension": Float64})
        pub = probe.create_publisher(Float64, "/a/tension_command", 10)
        for n in (a, b, probe):
            ex.add_node(n)
        assert spin_until(ex, lambda: probe.msgs["/a/tension"] and probe.msgs["/b/tension"], 20)
        t1 = 1.2 * a.params.tension
        pub.publish(Float64(data=t1))
        assert spin_until(ex, lambda: probe.last("/a/tension").data == t1, 10)
        spin_for(ex, 0.3)
        assert probe.last("/b/tension").data == b.params.tension
        assert b.command == b.params.tension


def test_divergence_is_reported_publishing_stops_and_reset_recovers():
    # commands can no longer drive the run out of its physics, so the runaway is injected: the
    # top node flung upwards at 20 m/s strains the tendon far beyond yield within a step or two
    with ros_context() as (ctx, ex):
        sim = make_sim(ctx, real_time_factor=10.0, diagnostics_rate=20.0)
        probe = Probe(ctx, TOPICS)
        for n in (sim, probe):
            ex.add_node(n)
        assert spin_until(ex, lambda: len(probe.msgs["stress/total"]) > 5, 20)
        with sim._lock:  # between two steps of the pacing thread
            qd = sim.stepper.qd.copy()
            qd[-2] = 20.0
            sim.stepper.set_state(sim.stepper.q, qd, time=sim.stepper.time)
        assert spin_until(ex, lambda: sim.stepper.status == "failed", 60)
        assert "strain" in sim.stepper.message
        spin_for(ex, 0.5)  # deliver what was published before the failure
        # nothing beyond the physical bound was published
        limit = sim.params.divergence_strain_factor * sim.params.yield_stress
        assert max(m.data for _, m in probe.msgs["stress/total"]) < limit
        count = len(probe.msgs["tip_displacement"])
        spin_for(ex, 0.5)
        assert len(probe.msgs["tip_displacement"]) == count   # no numbers after the failure
        assert all(math.isfinite(m.vector.x) for _, m in probe.msgs["tip_displacement"])
        assert spin_until(ex, lambda: probe.msgs["/diagnostics"] and diag_values(
            probe.last("/diagnostics"))[0] == DiagnosticStatus.ERROR, 5)
        assert "diverged" in diag_values(probe.last("/diagnostics"))[1]
        assert sim.set_parameters([Parameter("tension", value=1.5e7)])[0].successful
        assert call(ex, probe, Trigger, "reset", Trigger.Request()).success
        assert spin_until(ex, lambda: len(probe.msgs["tip_displacement"]) > count + 10, 10)
        assert sim.stepper.status == "running"


@pytest.mark.parametrize("factor", [1.0, 2.0])
def test_pacing_tracks_wall_clock(factor):
    with ros_context() as (ctx, ex):
        sim = make_sim(ctx, real_time_factor=factor)
        probe = Probe(ctx, {"tip_displacement": Vector3Stamped})
        for n in (sim, probe):
            ex.add_node(n)
        assert spin_until(ex, lambda: probe.msgs["tip_displacement"], 10)
        start_wall, first = probe.msgs["tip_displacement"][0]
        start_sim = from_msg(first.header.stamp)
        spin_for(ex, 3.0)
        wall, last = probe.msgs["tip_displacement"][-1]
        sim_elapsed = from_msg(last.header.stamp) - start_sim
        # a shared machine: 10 % of the elapsed time plus a few ticks
        assert sim_elapsed == pytest.approx(factor * (wall - start_wall), rel=0.1, abs=0.1)


def test_qos_is_overridable_by_parameters():
    from rclpy.qos import ReliabilityPolicy

    with ros_context() as (ctx, ex):
        sim = make_sim(ctx, **{
            "qos_overrides./tip_displacement.publisher.reliability": "best_effort",
            "qos_overrides./tip_displacement.publisher.depth": 123,
            "qos_overrides./tension_command.subscription.depth": 7})
        ex.add_node(sim)
        assert sim.pub_tip.qos_profile.reliability == ReliabilityPolicy.BEST_EFFORT
        assert sim.pub_tip.qos_profile.depth == 123
        assert sim.pub_tension.qos_profile.reliability == ReliabilityPolicy.RELIABLE
        sub = next(s for s in sim.subscriptions if s.topic_name == "/tension_command")
        assert sub.qos_profile.depth == 7


# ---- safety: what another node on the graph cannot do ------------------------------------------
def test_command_limits_are_read_only_unless_allowed_at_start_up():
    with ros_context() as (ctx, ex):
        sim = make_sim(ctx, real_time_factor=0.0)
        ex.add_node(sim)
        for name, value in (("tension_min", -1.0e9), ("tension_max", 1.0e12),
                            ("utilisation_trip", 10.0), ("tension_rate_limit", 1.0e12)):
            assert not sim.set_parameters([Parameter(name, value=value)])[0].successful
        assert sim.params.tension_min == 0.0
    with ros_context() as (ctx, ex):
        sim = make_sim(ctx, real_time_factor=0.0, allow_live_limits=True)
        ex.add_node(sim)
        # a limit that would leave the tension applied now outside its range is refused whole
        result = sim.set_parameters_atomically([Parameter("tension_min", value=0.0),
                                                Parameter("tension_max", value=1.0e6)])
        assert not result.successful and "outside" in result.reason
        assert sim.params.tension_max == 49050000.0
        assert sim.set_parameters([Parameter("tension_max", value=3.0e7)])[0].successful
        assert sim.params.tension_max == 3.0e7
        assert not sim.set_parameters([Parameter("tension_min", value=-1.0)])[0].successful


@pytest.mark.parametrize("changes,words", [
    (dict(bogus_key=3), "unknown parameter"),
    (dict(tension=-1.0e9), "tension"),
    (dict(tension_min=2.0e7), "outside the command limits"),
])
def test_bad_start_up_values_and_unknown_names_are_refused(changes, words):
    from rclpy.exceptions import ParameterException

    from tlp_tether_sim.model import ParameterError

    with ros_context() as (ctx, _):
        with pytest.raises((ParameterError, ParameterException), match=words):
            make_sim(ctx, **changes)


def test_max_steps_per_tick_zero_is_refused():
    from rclpy.exceptions import InvalidParameterValueException

    with ros_context() as (ctx, _):
        with pytest.raises(InvalidParameterValueException):
            make_sim(ctx, max_steps_per_tick=0)


@pytest.mark.parametrize("text,words,before_init", [
    ("a: [unclosed\n", "not valid YAML", True),
    (None, "cannot read it", True),
    # the node itself refuses an unknown name, after rclpy.init: a process
    ("/**:\n  ros__parameters:\n    bogus_key: 3\n", "unknown parameter(s) 'bogus_key'", False),
    ("- just a list\n", "expected '<node name>: ros__parameters", True),
])
def test_params_file_errors_exit_2_with_one_line(tmp_path, monkeypatch, capsys, text, words,
                                                 before_init):
    import subprocess
    import sys

    from tlp_tether_sim.nodes import simulator

    path = tmp_path / "params.yaml"
    if text is not None:
        path.write_text(text)
    args = ["--ros-args", "--params-file", str(path)]
    if not before_init:  # as a user starts the node (a process)
        r = subprocess.run([sys.executable, "-m", "tlp_tether_sim.nodes.simulator", *args],
                           capture_output=True, text=True, timeout=60)
        code, err = r.returncode, r.stderr
    else:  # the file's own errors: the node's entry in this process, refused before rclpy.init

        def init(*_, **__):
            raise AssertionError("rclpy.init reached: the params file was not refused first")

        monkeypatch.setattr("rclpy.init", init)
        code, err = simulator.main(args), capsys.readouterr().err
    assert code == 2
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert len(lines) == 1 and words in lines[0], err


@pytest.mark.parametrize("changes,level,words", [
    (dict(allowable_fraction_storm=0.3), DiagnosticStatus.WARN, "utilisation"),
    (dict(yield_stress=1.5e8), DiagnosticStatus.ERROR, "above the yield stress"),
])
def test_diagnostics_warn_above_the_allowable_and_error_above_yield(changes, level, words):
    with ros_context() as (ctx, ex):
        sim = make_sim(ctx, real_time_factor=5.0, diagnostics_rate=10.0, **changes)
        probe = Probe(ctx, {"/diagnostics": DiagnosticArray})
        for n in (sim, probe):
            ex.add_node(n)
        assert spin_until(ex, lambda: len(probe.msgs["/diagnostics"]) > 3, 20)
        got, message, values = diag_values(probe.last("/diagnostics"))
        assert got == level and words in message
        assert float(values["utilisation"]) > 1.0


def test_rogue_square_wave_over_ros_is_slew_limited_and_stays_below_the_trip():
    from tlp_tether_sim.model import natural_frequencies

    with ros_context() as (ctx, ex):
        sim = make_sim(ctx, real_time_factor=5.0, diagnostics_rate=10.0)
        probe = Probe(ctx, {"stress/total": Float64, "/diagnostics": DiagnosticArray})
        pub = probe.create_publisher(Float64, "tension_command", 10)
        for n in (sim, probe):
            ex.add_node(n)
        p = sim.params
        f = natural_frequencies(Beam.from_parameters(p), p.tension).axial_hz[0]
        assert spin_until(ex, lambda: probe.msgs["stress/total"], 20)
        start = sim.stepper.time
        while sim.stepper.time < start + 20.0:  # 20 s of sim time at 5x
            high = math.sin(2 * math.pi * f * sim.stepper.time) >= 0
            pub.publish(Float64(data=p.tension_max if high else p.tension_min))
            spin_for(ex, 0.002)
        spin_for(ex, 0.3)
        _, _, values = diag_values(probe.last("/diagnostics"))
        assert int(values["rate_limited_steps"]) > 100
        assert float(values["peak_utilisation"]) < p.utilisation_trip
        limit = p.utilisation_trip * p.allowable_stress
        assert max(m.data for _, m in probe.msgs["stress/total"]) < limit
        assert sim.stepper.status == "running"


def test_when_behind_services_and_diagnostics_stay_responsive():
    # each step made to cost 5 ms of wall time: 10x real time needs 2.5 s per second
    import time as _time

    with ros_context() as (ctx, ex):
        sim = make_sim(ctx, real_time_factor=10.0, diagnostics_rate=10.0)
        real_step = sim.stepper.step

        def slow_step(tension=None):
            _time.sleep(0.005)
            real_step(tension)

        sim.stepper.step = slow_step
        # the pacing thread's ticks between two diagnostics: the lock is free between ticks,
        # so the executor's timer gets in after one or two of them (the old node's single
        # callback stepped for seconds); counted, not timed, so a loaded machine passes
        ticks, real_diagnostics = [], sim._diagnostics

        def counted_diagnostics():
            ticks.append(sim._pacing.ticks)
            real_diagnostics()

        sim._diagnostics_timer.callback = counted_diagnostics
        probe = Probe(ctx, {"/diagnostics": DiagnosticArray})
        for n in (sim, probe):
            ex.add_node(n)
        assert spin_until(ex, lambda: len(probe.msgs["/diagnostics"]) >= 20
                          and sim.overruns > 10, 30)
        assert ticks[-1] >= 20 and max(np.diff(ticks)) <= 10, ticks
        assert call(ex, probe, SetBool, "pause", SetBool.Request(data=False)).success
        level, message, values = diag_values(probe.last("/diagnostics"))
        assert level == DiagnosticStatus.WARN and "falling behind" in message
        assert int(values["overruns"]) > 10 and int(values["dropped_steps"]) > 100


def test_live_design_checks_utilisation_fatigue_rate_and_unloading():
    with ros_context() as (ctx, ex):
        sim = make_sim(ctx, real_time_factor=50.0, diagnostics_rate=5.0, fatigue_window=60.0)
        probe = Probe(ctx, {"utilisation": Float64, "stress/total": Float64,
                            "fatigue/damage_rate": Float64, "/diagnostics": DiagnosticArray})
        for n in (sim, probe):
            ex.add_node(n)
        assert spin_until(ex, lambda: len(probe.msgs["fatigue/damage_rate"]) >= 4, 30)
        with sim._lock:  # the pacing thread steps no more: what arrives last is the state now
            sim.paused = True
        spin_for(ex, 1.0)
        # the utilisation is the code check's of the state now, at least the total stress
        # over the allowable, 0.8 x yield
        u = np.array([m.data for _, m in probe.msgs["utilisation"]][-20:])
        assert u[-1] == pytest.approx(sim.stepper.utilisation()[0], rel=1e-12) and len(u) == 20
        total = probe.last("stress/total").data
        assert u[-1] * sim.params.allowable_stress >= total
        rate = probe.last("fatigue/damage_rate").data
        assert rate > 0.0  # Hs = 15 m: cycles close within the window
        # the rate is the closed-cycle damage over the window at the most loaded section
        assert rate == pytest.approx(sim.damage_rate[0], rel=1e-12)
        _, _, values = diag_values(probe.last("/diagnostics"))
        assert values["unloaded_since_start"] == "false"
        assert float(values["min_effective_tension_n"]) > 1.0e7
        assert float(values["fatigue_life_years_at_this_rate"]) > 0
    with ros_context() as (ctx, ex):
        # the lab beam at zero top tension: the dry top is in compression (unloaded)
        sim = make_sim(ctx, preset="lab_beam", real_time_factor=1.0, diagnostics_rate=10.0)
        probe = Probe(ctx, {"/diagnostics": DiagnosticArray})
        for n in (sim, probe):
            ex.add_node(n)
        assert spin_until(ex, lambda: len(probe.msgs["/diagnostics"]) >= 3, 20)
        level, message, values = diag_values(probe.last("/diagnostics"))
        assert level == DiagnosticStatus.ERROR and "unloading" in message
        assert values["unloaded_since_start"] == "true"


def test_every_declared_parameter_is_known_to_the_params_file_check():
    from tlp_tether_sim.nodes.controller import Controller
    from tlp_tether_sim.nodes.ros_parameters import KNOWN_NAMES

    with ros_context() as (ctx, _):
        for node in (make_sim(ctx), Controller(context=ctx)):
            rclpy_own = {"use_sim_time", "start_type_description_service"}
            declared = {name for name in node._parameters
                        if not name.startswith("qos_overrides.") and name not in rclpy_own}
            assert declared <= KNOWN_NAMES, declared - KNOWN_NAMES
            node.destroy_node()


def test_the_simulator_publishes_exactly_the_interface_table():
    from tlp_tether_sim.interface import TOPICS

    with ros_context() as (ctx, ex):
        sim = make_sim(ctx, namespace="/ifc", real_time_factor=0.0, publish_clock=True)
        ex.add_node(sim)
        spin_for(ex, 0.2)
        pubs = dict(sim.get_publisher_names_and_types_by_node("simulator", "/ifc"))
        subs = dict(sim.get_subscriber_names_and_types_by_node("simulator", "/ifc"))
        for t in TOPICS:
            full = t.name if t.name.startswith("/") else f"/ifc/{t.name}"
            have = pubs if t.direction == "pub" else subs
            assert have.get(full) == [t.type], (t.name, have.get(full))
        ours = {n for n in pubs if n not in ("/rosout", "/parameter_events")}
        assert ours == {t.name if t.name.startswith("/") else f"/ifc/{t.name}"
                        for t in TOPICS if t.direction == "pub"}


def test_clock_is_published_once_per_step_taken():
    from rosgraph_msgs.msg import Clock

    with ros_context() as (ctx, ex):
        sim = make_sim(ctx, real_time_factor=2.0, publish_clock=True)
        probe = Probe(ctx, {"/clock": Clock})
        for n in (sim, probe):
            ex.add_node(n)
        spin_for(ex, 2.0)
        times = [from_msg(m.clock) for _, m in probe.msgs["/clock"]]
        assert len(times) > 50
        steps = np.round(np.array(times) / sim.params.time_step)
        assert np.all(np.diff(steps) == 1)  # every step once (the old node: each value ~4 times)


def test_live_current_with_a_missing_table_is_refused_with_the_reason():
    from tlp_tether_sim.model import ParameterError

    with ros_context() as (ctx, ex):
        with pytest.raises(ParameterError, match="current_table"):
            make_sim(ctx, current_profile="table", current_table="/nonexistent/c.yaml",
                     current_speed=0.5)
        # refused at start-up even in still water: a live current would need the table
        with pytest.raises(ParameterError, match="needs current_table"):
            make_sim(ctx, real_time_factor=0.0, current_profile="table")


def test_motion_mode_publishes_the_platform_force_and_refuses_tension_commands():
    with ros_context() as (ctx, ex):
        sim = make_sim(ctx, real_time_factor=0.0, top_boundary="motion",
                       significant_wave_height=0.0, heave_amplitude=0.05,
                       heave_frequency=2 * math.pi / 20.0)
        probe = Probe(ctx, {"tension": Float64, "top_force": Vector3Stamped,
                            "/diagnostics": DiagnosticArray})
        pub = probe.create_publisher(Float64, "tension_command", 10)
        for n in (sim, probe):
            ex.add_node(n)
        assert spin_until(ex, lambda: len(probe.msgs["tension"]) > 400, 30)  # 8 s at 50 Hz
        pub.publish(Float64(data=sim.params.tension * 1.1))
        assert spin_until(ex, lambda: sim.refused_commands == 1, 10)
        p = sim.params
        tensions = np.array([m.data for _, m in probe.msgs["tension"]])
        swing = p.axial_stiffness / p.length * 0.05  # EA/L times the heave
        assert tensions.max() - p.tension == pytest.approx(swing, rel=0.05)
        assert call(ex, probe, SetBool, "pause", SetBool.Request(data=True)).success
        spin_for(ex, 0.3)  # what was published has arrived
        # heave only: straight, the force on the platform is minus the tension
        fx, fz = sim.stepper.platform_force
        assert fz == pytest.approx(-sim.stepper.top_tension, rel=1e-12) and fx == 0.0
        forces = np.array([m.vector.z for _, m in probe.msgs["top_force"]])
        assert -forces.min() == pytest.approx(tensions.max(), rel=1e-3)
        assert spin_until(ex, lambda: probe.msgs["/diagnostics"]
                          and diag_values(probe.last("/diagnostics"))[2]["refused_commands"]
                          == "1", 10)
        assert diag_values(probe.last("/diagnostics"))[2]["top_boundary"] == "motion"


def test_platform_motion_topic_drives_the_top_and_a_silent_sensor_is_reported():
    from geometry_msgs.msg import PoseStamped

    with ros_context() as (ctx, ex):
        sim = make_sim(ctx, top_boundary="motion", motion_source="topic", motion_timeout=0.1,
                       diagnostics_rate=20.0)
        probe = Probe(ctx, {"/diagnostics": DiagnosticArray})
        pub = probe.create_publisher(PoseStamped, "platform_motion", 100)
        for n in (sim, probe):
            ex.add_node(n)
        neutral = sim.stepper.tip.transverse

        def send(surge: float, stamp=None) -> None:
            msg = PoseStamped()
            msg.header.stamp = (stamp or probe.get_clock().now()).to_msg()
            msg.pose.position.x = surge
            msg.pose.orientation.w = 1.0
            pub.publish(msg)

        start = probe.get_clock().now()
        ramp = 0.5  # m/s of surge, sent at 50 Hz for 2 s
        sensor = probe.create_timer(
            0.02, lambda: send(ramp * (probe.get_clock().now() - start).nanoseconds * 1e-9))
        spin_for(ex, 2.0)
        sensor.cancel()
        sent = ramp * (probe.get_clock().now() - start).nanoseconds * 1e-9
        spin_for(ex, 0.3)  # the jitter buffer drains: the top holds the last pose
        assert sim.stepper.tip.transverse - neutral == pytest.approx(sent, abs=0.05)
        assert sim.stepper.qd[-1] == 0.0  # held
        send(math.nan)
        send(0.0, stamp=start)  # out of order
        assert spin_until(ex, lambda: sim.refused_motion_samples == 2, 5)
        assert spin_until(ex, lambda: diag_values(probe.last("/diagnostics"))[0]
                          == DiagnosticStatus.ERROR, 5)
        level, message, values = diag_values(probe.last("/diagnostics"))
        assert "platform_motion" in message and values["refused_motion_samples"] == "2"


def test_an_unstamped_jump_on_platform_motion_is_ramped_not_obeyed_at_once():
    from geometry_msgs.msg import PoseStamped

    with ros_context() as (ctx, ex):
        sim = make_sim(ctx, top_boundary="motion", motion_source="topic",
                       significant_wave_height=0.0)
        probe = Probe(ctx, {})
        pub = probe.create_publisher(PoseStamped, "platform_motion", 100)
        for n in (sim, probe):
            ex.add_node(n)
        neutral = sim.stepper.tip.transverse
        msg = PoseStamped()  # stamp 0: as `ros2 topic pub` sends it
        msg.pose.position.x = 1.5
        msg.pose.orientation.w = 1.0
        sent = 0

        def send():
            nonlocal sent
            pub.publish(msg)
            sent += 1

        timer = probe.create_timer(0.05, send)
        assert spin_until(ex, lambda: sim.stepper.tip.transverse - neutral > 1.49, 10)
        timer.cancel()
        assert sim.stepper.status == "running"
        assert sim.limiter.limited >= 10  # 1.5 m at 5 m/s: 15 steps of 0.02 s
        assert sim.refused_motion_samples == 0  # each taken, stamped on arrival


def test_a_live_harmonic_amplitude_change_is_ramped_not_a_jump():
    # 20 m of surge set at once would put the connector up to 20 m away in one step (a fibre
    # strain far beyond the check); through a 1 m/s slew limit the run goes on. The harmonic
    # itself moves at most 1 m/s (20 m at 0.05 rad/s): a faster sideways top bends the finely
    # meshed tendon beyond the check at the kink it makes, which is physics, not this test.
    def run(limit):
        with ros_context() as (ctx, ex):
            sim = make_sim(ctx, real_time_factor=0.0, top_boundary="motion",
                           significant_wave_height=0.0, surge_frequency=0.05, surge_phase=1.0,
                           motion_speed_limit=limit)
            ex.add_node(sim)
            assert spin_until(ex, lambda: sim.stepper.time > 2.0, 20)
            assert sim.set_parameters([Parameter("surge_amplitude", value=20.0)])[0].successful
            t_set = sim.stepper.time
            spin_until(ex, lambda: sim.stepper.time > t_set + 20.0
                       or sim.stepper.status != "running", 30)
            return sim.stepper.status, sim.stepper.message, sim.limiter.limited, sim.stepper.qd[-1]

    status, message, limited, rate = run(1.0)
    assert status == "running", message
    assert limited > 0 and abs(rate) <= 1.0 + 1e-9
    status, message, _, _ = run(100.0)  # the largest limit allowed: the jump stops the run
    assert status == "failed", message  # the strain check or Newton stops it, before publishing


def test_a_tendon_in_3d_publishes_its_out_of_plane_components():
    # a sea at 90 deg: the tendon moves in y only (v stays exactly 0), so vector.y carries
    # w(L), top_force its y (the follower tension along the top's tangent) and tether_shape
    # its poses' y; the shape's top pose is the tip of the same stamp
    with ros_context() as (ctx, ex):
        sim = make_sim(ctx, real_time_factor=0.0, wave_heading=90.0, shape_rate=10.0,
                       tension_direction="follower")
        probe = Probe(ctx, {**TOPICS, "top_force": Vector3Stamped})
        for n in (sim, probe):
            ex.add_node(n)
        assert sim.stepper.dims == 3
        assert spin_until(ex, lambda: len(probe.msgs["tether_shape"]) > 3
                          and len(probe.msgs["top_force"]) > 50, 60)
        tips = {from_msg(m.header.stamp): m for _, m in probe.msgs["tip_displacement"]}
        assert all(m.vector.x == 0.0 for m in tips.values())
        assert max(abs(m.vector.y) for m in tips.values()) > 0.0
        forces = [m for _, m in probe.msgs["top_force"]]
        assert all(m.vector.x == 0.0 for m in forces)
        assert max(abs(m.vector.y) for m in forces) > 0.0
        matched = 0
        for _, shape in probe.msgs["tether_shape"]:
            tip = tips.get(from_msg(shape.header.stamp))
            assert all(p.pose.position.x == 0.0 for p in shape.poses)
            if tip is not None:
                assert shape.poses[-1].pose.position.y == tip.vector.y
                matched += 1
        assert matched > 0
        assert max(abs(p.pose.position.y) for _, s in probe.msgs["tether_shape"]
                   for p in s.poses) > 0.0
