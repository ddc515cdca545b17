"""Design checks against hand calculations and closed forms; storm extremes; fatigue."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tlp_tether_sim.analysis.design import design_checks
from tlp_tether_sim.model import Stepper, load_preset, static_equilibrium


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
    # at rest, the static state: the axial-plus-bending figure, and the code check's von
    # Mises with the hoop stress of 315 m of sea at the inner fibre in quadrature (sealed)
    assert rows.utilisation_axial_bending[0] == pytest.approx(hand, rel=1e-9)
    ro, ri = p.outer_diameter / 2, p.inner_diameter / 2
    deviatoric = p.fluid_density * p.gravity * p.still_water_level * ro**2 / (ro**2 - ri**2)
    mises = math.hypot(hand, math.sqrt(3) * deviatoric / (0.8 * p.yield_stress))
    assert rows.utilisation[0] == pytest.approx(mises, rel=1e-9)
    checks = design_checks(rows, p, x=s.beam.x, envelope=s.tension_envelope(),
                           utilisation_envelope=s.utilisation_envelope())
    assert checks["utilisation"]["max"] == pytest.approx(mises, rel=1e-6)
    assert checks["utilisation"]["axial_bending_max"] == pytest.approx(hand, rel=1e-6)
    assert checks["utilisation"]["governing"] == "von Mises"
    assert not checks["utilisation"]["fails"]
    # per section: the same hand formula at every node (interior nodes: F(x_i); the top: the
    # last segment's midpoint), its maximum at the anchor
    per = np.array(checks["utilisation"]["per_section"]["max"])
    x = s.beam.x
    centres = np.concatenate(([h / 2], x[1:-1], [p.length - h / 2]))
    hand_x = p.tension + wet * (p.length - centres)
    pressure = deviatoric * (p.still_water_level - x) / p.still_water_level
    hand_u = np.hypot(hand_x / p.area, math.sqrt(3) * pressure) / p.allowable_stress
    assert per == pytest.approx(hand_u, rel=1e-6)
    assert per.max() == pytest.approx(checks["utilisation"]["max"], rel=1e-12)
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


# ---- storm extremes -----------------------------------------------------------------------------
@pytest.mark.parametrize("tail", ["max", "min"])
def test_gumbel_fit_recovers_known_parameters(tail):
    from scipy import stats

    from tlp_tether_sim.assess import gumbel_fit

    dist = stats.gumbel_r if tail == "max" else stats.gumbel_l
    sample = dist.rvs(loc=200.0e6, scale=5.0e6, size=4000, random_state=np.random.default_rng(1))
    fit = gumbel_fit(sample, tail=tail, percentile=0.9)
    assert fit["location"] == pytest.approx(200.0e6, rel=0.005)  # 0.2 scale
    assert fit["scale"] == pytest.approx(5.0e6, rel=0.04)
    assert fit["mpm"] == fit["location"]
    want = dist.ppf(0.9 if tail == "max" else 0.1, 200.0e6, 5.0e6)
    assert fit["quantile"] == pytest.approx(want, rel=0.005)
    assert fit["probplot_r"] > 0.995 and fit["ks_pvalue"] > 0.05
    with pytest.raises(ValueError):
        gumbel_fit(sample[:2])


def test_assess_storm_command(tmp_path):
    import json
    import subprocess
    import sys

    r = subprocess.run([sys.executable, "-m", "tlp_tether_sim", "assess", "storm", "--duration",
                        "120", "--seeds", "4", "--workers", "2", "--out", str(tmp_path)],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    res = json.loads((tmp_path / "storm.json").read_text())
    q = res["quantities"]
    assert len(q["max_total_stress"]["samples"]) == 4
    assert q["max_total_stress"]["quantile"] > q["max_total_stress"]["mpm"]
    assert q["min_effective_tension"]["quantile"] < q["min_effective_tension"]["mpm"]
    assert (tmp_path / "storm_probability.png").stat().st_size > 10_000
    assert "MPM" in (tmp_path / "storm.md").read_text()
    from cli_helpers import cli  # the refusal through the command's entry, in-process

    again = cli("assess", "storm", "--duration", "120", "--seeds", "4", "--out", tmp_path,
                timeout=300)
    assert again.returncode == 2 and "--overwrite" in again.stderr


# ---- fatigue ------------------------------------------------------------------------------------
def test_constant_amplitude_fatigue_against_a_hand_count():
    from tlp_tether_sim.analysis.fatigue import DNV_D_CATHODIC, StreamingFatigue

    cycles, s_range, mean = 1000, 60.0e6, 150.0e6
    t = np.arange(cycles * 40 + 1) / 40.0
    stress = mean + 0.5 * s_range * np.cos(2 * np.pi * t)  # starts and ends on a peak
    for scf, thickness in ((1.0, 0.025), (1.2, 0.03)):
        counter = StreamingFatigue(1, thickness=thickness, curve=DNV_D_CATHODIC,
                                   stress_concentration_factor=scf)
        for chunk in np.array_split(stress, 13):
            counter.feed(chunk[:, None])
        damage, counted = counter.result()
        # by hand: S = 60 MPa x SCF x (t / 25 mm)^0.2, beyond the knee (N > 1e6): m = 5
        s = 60.0 * scf * max(1.0, thickness / 0.025) ** 0.2
        n_fail = 10**15.606 * s**-5
        assert 10**11.764 * s**-3 > 1e6  # the second slope applies
        assert counted[0] == pytest.approx(cycles)
        assert damage[0] == pytest.approx(cycles / n_fail, rel=1e-9)


def test_two_sea_state_diagram_against_its_parts(tmp_path):
    import json
    import subprocess
    import sys

    from tlp_tether_sim.assess import combine_damage
    from tlp_tether_sim.sweep import make_task, run_task

    scatter = tmp_path / "two.yaml"
    scatter.write_text(
        "curve: D-cathodic\nstress_concentration_factor: 1.5\ndesign_fatigue_factor: 10\n"
        "duration: 200\nsea_states:\n"
        "  - {name: a, significant_wave_height: 4.0, peak_period: 9.0, probability: 0.7}\n"
        "  - {name: b, significant_wave_height: 12.0, peak_period: 14.0, hours_per_year: 876.6}\n")
    r = subprocess.run([sys.executable, "-m", "tlp_tether_sim", "assess", "fatigue", "--scatter",
                        str(scatter), "--workers", "2", "--out", str(tmp_path / "o")],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    res = json.loads((tmp_path / "o" / "fatigue.json").read_text())
    # each sea state's damage, by an independent run of it
    parts = [np.array(run_task(make_task(preset="tether", duration=200.0, seed=1, fatigue=True,
                                         changes={"significant_wave_height": hs,
                                                  "spectrum": "jonswap", "peak_period": tp,
                                                  "stress_concentration_factor": 1.5}))
                      ["damage_per_section"]) for hs, tp in ((4.0, 9.0), (12.0, 14.0))]
    year = 365.25 * 86400
    shares = [0.7, 876.6 * 3600 / year]
    annual = sum(f * year / 200.0 * d for f, d in zip(shares, parts))
    k = int(np.argmax(annual))
    assert res["fatigue_life_years"] == pytest.approx(1.0 / annual[k], rel=1e-9)
    assert res["design_life_years"] == pytest.approx(0.1 / annual[k], rel=1e-9)
    assert [s["annual_damage"] for s in res["sea_states"]] == pytest.approx(
        [f * year / 200.0 * d[k] for f, d in zip(shares, parts)], rel=1e-9)
    assert combine_damage(parts, shares, [200.0, 200.0], 10.0)["section"] == k
    assert (tmp_path / "o" / "fatigue_damage.png").exists()


@pytest.mark.parametrize("text,words", [
    ("sea_states: []\n", "non-empty list"),
    ("sea_states:\n  - {significant_wave_height: 2}\n", "give 'probability' or 'hours_per_year'"),
    ("sea_states:\n  - {significant_wave_height: 2, probability: 0.8}\n"
     "  - {significant_wave_height: 3, probability: 0.8}\n", "add up to 1.6"),
    ("curve: Z\nsea_states:\n  - {significant_wave_height: 2, probability: 0.5}\n", "S-N curve"),
    ("typo: 1\nsea_states:\n  - {significant_wave_height: 2, probability: 0.5}\n", "unknown key"),
])
def test_bad_scatter_files_are_refused(tmp_path, text, words):
    from tlp_tether_sim.assess import read_scatter
    from tlp_tether_sim.model import ParameterError

    path = tmp_path / "s.yaml"
    path.write_text(text)
    with pytest.raises(ParameterError, match=words):
        read_scatter(path)


def test_memory_does_not_grow_with_the_stress_history():
    # a 3-hour run at N = 100 must stay below 500 MB: 400 s gets the pro-rata 18.5 MB. The old
    # run kept the total stress at every node for every step (16 MB here, plus its copies).
    import tracemalloc

    from tlp_tether_sim.cli import simulate

    p = load_preset("tether", nodes=100)
    simulate(p, 2.0)  # compiled and cached outside the measurement
    tracemalloc.start()
    records, _, counter = simulate(p, 400.0)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert peak < 500e6 * 400.0 / 10800.0, peak / 1e6
    assert counter.result()[0].shape == (101,) and len(records) == 20000
