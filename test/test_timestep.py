"""The time step from the drive's frequency content and the axial modes, and the default mesh."""

import json
import math

import numpy as np
import pytest
from rclpy.parameter import Parameter

from tlp_tether_sim.control import make_law, run_law
import functools

from tlp_tether_sim.convergence import (BOUNDARIES, MESH_TOLERANCE, PRESET_NAMES,
                                        converged_frequencies, transverse_frequencies)
from tlp_tether_sim.model import TONNE_FORCE, ParameterError, Stepper, load_preset
from tlp_tether_sim.model.timestep import (AXIAL_STEPS_PER_PERIOD, STEPS_PER_PERIOD,
                                           first_axial_hz, largest_time_step, resolve_time_step)

T0 = 1562.5 * TONNE_FORCE


@functools.cache
def _reference(preset: str, boundary: str, tension: float | None) -> np.ndarray:
    """The Richardson-extrapolated frequencies of the convergence table [Hz], once each."""
    changes = dict(BOUNDARIES[boundary], **({} if tension is None else {"tension": tension}))
    return converged_frequencies(preset, **changes)


def _mesh_errors(preset: str, boundary: str, nodes: int, tension: float | None = None
                 ) -> np.ndarray:
    """Relative errors of the lowest three transverse frequencies at ``nodes`` [-]
    (:func:`~tlp_tether_sim.convergence.mesh_errors` with the references kept)."""
    changes = dict(BOUNDARIES[boundary], **({} if tension is None else {"tension": tension}))
    return (transverse_frequencies(preset, nodes, **changes)
            / _reference(preset, boundary, tension) - 1.0)


@pytest.mark.parametrize("preset", PRESET_NAMES)
@pytest.mark.parametrize("boundary", sorted(BOUNDARIES))
def test_the_default_mesh_is_converged_for_every_preset_and_boundary(preset, boundary):
    p = load_preset(preset)
    tensions = {"tether": (0.0, p.tension, 4687.5 * TONNE_FORCE),
                "lab_beam": (0.0, 25 * p.buoyancy_force, 100 * p.buoyancy_force)}[preset]
    for tension in tensions:
        err = _mesh_errors(preset, boundary, p.nodes, tension)
        if np.isnan(err).any():  # a pinned anchor and nothing holding the beam up: buckled
            assert preset == "lab_beam" and tension == 0.0 and "pinned" in boundary
            assert np.isnan(err[0]) and not np.isnan(err[1:]).any()
        assert np.nanmax(np.abs(err)) < MESH_TOLERANCE, (preset, boundary, tension, err)
    # ... and the paper's 14 nodes are not (what the default replaces)
    assert np.nanmax(np.abs(_mesh_errors(preset, boundary, 14))) > 5 * MESH_TOLERANCE


def test_a_constant_tension_keeps_the_step_and_slow_laws_need_only_their_own_period():
    p = load_preset("tether")
    assert resolve_time_step(p, 0.0) == (p, "")
    dt, reason = largest_time_step(p, 0.1)  # far below the 3.95 Hz axial mode: quasi-static
    assert dt == pytest.approx(1.0 / (STEPS_PER_PERIOD * 0.1)) and "drive" in reason


@pytest.mark.parametrize("omega", [6.0, 9.0, 12.0, 15.0])
def test_harmonic_tension_near_the_axial_mode_gets_a_step_that_resolves_it(omega):
    p = load_preset("tether")
    law = make_law("harmonic", t0=T0, amplitude=0.2 * T0, omega=omega)
    q, note = resolve_time_step(p, law.content_hz)
    f_axial = first_axial_hz(p)
    if omega / (2 * math.pi) < 0.25 * f_axial:  # 6 rad/s: quasi-static, the default stays
        assert q is p and note == ""
    else:
        assert q.time_step <= 1.0 / (AXIAL_STEPS_PER_PERIOD * f_axial)
        assert p.time_step / q.time_step == pytest.approx(round(p.time_step / q.time_step))
        assert "axial mode" in note and f"{p.time_step:g} s" in note
        with pytest.raises(ParameterError, match=r"'time_step' = 0.02 .*\(0, 0.01"):
            resolve_time_step(p, law.content_hz, explicit=True)


def test_the_chosen_step_gives_the_peak_stress_of_a_four_times_finer_one():
    # omega = 15 rad/s is 0.6 of the first axial frequency: the case the default step missed
    p = load_preset("tether", significant_wave_height=0.0)
    law = make_law("harmonic", t0=T0, amplitude=0.2 * T0, omega=15.0)
    q, _ = resolve_time_step(p, law.content_hz)

    def peak(params):
        return run_law(Stepper(params), law, 60.0).max_total_stress.max()

    fine = peak(q.replace(time_step=q.time_step / 4))
    assert peak(q) == pytest.approx(fine, rel=0.01)
    assert abs(peak(p) / fine - 1) > abs(peak(q) / fine - 1)  # the default step is worse


def test_a_feedback_law_jumps_and_needs_the_axial_mode_resolved():
    p = load_preset("tether")
    law = make_law("feedback", t0=T0)
    assert math.isinf(law.content_hz)
    q, note = resolve_time_step(p, law.content_hz)
    assert q.time_step <= 1.0 / (AXIAL_STEPS_PER_PERIOD * first_axial_hz(p)) and "steps" in note


def test_simulate_chooses_the_step_says_so_and_refuses_a_chosen_step_too_long(tmp_path):
    out = tmp_path / "h.csv"
    from cli_helpers import cli  # the command's entry in-process (test_cli starts it whole)

    cmd = ["simulate", "--duration", "2", "--mode", "harmonic", "--amplitude", "1e6",
           "--frequency", "15", "--out", out]
    r = cli(*cmd, timeout=300)
    assert r.returncode == 0, r.stderr
    assert "time_step 0.02 s -> 0.01 s" in r.stderr
    side = json.loads(out.with_suffix(".json").read_text())
    assert side["parameters"]["time_step"] == 0.01 and "axial mode" in side["time_step_note"]
    bad = cli(*cmd, "--set", "time_step=0.02", "--overwrite", timeout=300)
    assert bad.returncode == 2 and "time_step" in bad.stderr and "(0, 0.0126" in bad.stderr


def test_the_node_refuses_a_harmonic_platform_motion_its_step_cannot_resolve():
    from ros_helpers import ros_context
    from test_simulator_node import make_sim

    p = load_preset("tether", top_boundary="motion")
    f_axial = first_axial_hz(p)  # fixed-fixed in motion
    too_fast = 2 * math.pi * 0.5 * f_axial  # half the axial frequency
    with ros_context() as (ctx, _):
        with pytest.raises(ParameterError, match="time_step"):
            make_sim(ctx, top_boundary="motion", heave_amplitude=0.01,
                     heave_frequency=too_fast)
        sim = make_sim(ctx, real_time_factor=0.0, top_boundary="motion", heave_amplitude=0.01,
                       heave_frequency=1.0)
        result = sim.set_parameters([Parameter("heave_frequency", value=too_fast)])[0]
        assert not result.successful and "time_step" in result.reason
        assert sim.params.heave_frequency == 1.0
        sim.destroy_node()
