"""Design checks against hand calculations and closed forms; storm extremes; fatigue."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tlp_tether_sim.analysis.design import design_checks, fatigue_counter
from tlp_tether_sim.model import Beam, Stepper, load_preset, static_equilibrium


def _calm_run(p, seconds=2.0):
    s = Stepper(p)
    rows = s.advance(p.tension, steps=int(seconds / p.time_step))
    return s, rows


def test_utilisation_of_a_static_case_against_a_hand_calculation():
    p = load_preset("tether", significant_wave_height=0.0)
    s, rows = _calm_run(p)
    # fully submerged, buoyant: the effective tension grows downwards, T + p (L - x); the
    # largest nodal value is the anchor's, from the first segment (its midpoint, x = h/2)
    wet = (p.fluid_density * p.displaced_area - p.mass_per_length) * p.gravity
    h = p.length / p.nodes
    hand = (p.tension + wet * (p.length - h / 2)) / p.area / (0.8 * p.yield_stress)
    assert p.allowable_stress_fraction == 0.8
    assert rows[0, 8] == pytest.approx(hand, rel=1e-9)  # at rest: the static state
    checks = design_checks(rows, p, x=s.beam.x, envelope=s.tension_envelope())
    assert checks["utilisation"]["max"] == pytest.approx(hand, rel=1e-6)
    assert not checks["utilisation"]["fails"]
    # the tension study's largest case fails the check and is above yield
    big = load_preset("tether", significant_wave_height=0.0, tension=4.598e7)
    s, rows = _calm_run(big)
    u = design_checks(rows, big, x=s.beam.x)["utilisation"]
    assert u["fails"] and u["above_yield"] and u["max_stress_over_yield"] > 1.3


def test_unloading_is_flagged_when_a_section_goes_slack_and_not_otherwise():
    # the lab beam at zero top tension: its top 0.22 m stand in air, their weight compresses
    # the section below them
    p = load_preset("lab_beam", significant_wave_height=0.0, tension=0.0)
    s, rows = _calm_run(p, 0.2)
    t = design_checks(rows, p, x=s.beam.x, envelope=s.tension_envelope())["tension"]
    assert t["unloading"] and t["min_n"] < 0 and t["sections_unloaded_x_m"]
    # by hand: compression from where the net buoyancy below no longer carries the dry weight
    dry = p.mass_per_length * p.gravity * (p.length - p.still_water_level)
    wet = (p.fluid_density * p.displaced_area - p.mass_per_length) * p.gravity
    x_star = p.still_water_level - dry / wet
    assert min(t["sections_unloaded_x_m"]) == pytest.approx(x_star, abs=p.length / p.nodes)
    p = load_preset("lab_beam", significant_wave_height=0.0, tension=5.2)  # 1 B
    s, rows = _calm_run(p, 0.2)
    t = design_checks(rows, p, x=s.beam.x, envelope=s.tension_envelope())["tension"]
    assert not t["unloading"] and t["min_n"] > 0 and t["sections_unloaded_x_m"] == []


def _tensioned_beam_closed_form(p, force):
    """Slopes and anchor moment of EI v'''' - T v'' = 0 with v(0) = 0, EI v''(0) = K v'(0),
    v''(L) = 0 and T v'(L) - EI v'''(L) = F (horizontal tip force, vertical dead-load T)."""
    ei, t, k, length = p.bending_stiffness, p.tension, p.base_spring_stiffness, p.length
    lam = math.sqrt(t / ei)
    b = force / t  # the shear condition leaves T B = F
    sh, ch = math.sinh(lam * length), math.cosh(lam * length)
    # unknowns C, D:  C ch + D sh = 0 (free top)  and the anchor: T C = K (B + lam D)
    if math.isinf(k):  # clamped: v'(0) = 0
        rows, rhs = [[ch, sh], [0.0, lam]], [0.0, -b]
    else:
        rows, rhs = [[ch, sh], [t, -k * lam]], [0.0, k * b]
    c, d = np.linalg.solve(rows, rhs)
    return b + lam * d, b + lam * (c * sh + d * ch), t * c


@pytest.mark.parametrize("stiffness", [5729577.951308232, 0.0, math.inf])
def test_flex_joint_angles_against_the_tensioned_beam_under_a_tip_force(stiffness):
    base = dict(significant_wave_height=0.0, gravity=0.0, fluid_density=0.0, tension=1.0e6,
                base_spring_stiffness=stiffness)
    force = 1.0e3  # slope ~ 1e-3: linear
    errors = []
    for nodes in (100, 200):
        p = load_preset("tether", nodes=nodes, **base)
        s = Stepper(p)
        q = static_equilibrium(s.beam, p.tension, tip_force=force)
        s.set_state(q, np.zeros_like(q))
        got = np.array(s.flex_joints())
        want = np.array(_tensioned_beam_closed_form(p, force))
        scale = np.array([abs(want[1]), abs(want[1]), max(abs(want[2]), 1.0)])
        errors.append(np.abs(got - want) / scale)
    assert np.all(errors[1] < 2e-4), errors  # measured <= 9.3e-5 at N = 200
    if stiffness not in (0.0, math.inf):
        assert errors[1][0] < 0.35 * errors[0][0]  # second order: about 4x per halving
    # the record columns use the same formulas
    rows = s.advance(np.full(1, p.tension))
    assert rows[0, 11] == pytest.approx(s.flex_joints()[0], rel=1e-12, abs=1e-15)
