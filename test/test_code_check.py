"""The pressure-aware code check against hand calculations written here with plain formulas:
pressures, Lamé, von Mises at both fibres, DNV-OS-F101 collapse, the two formats, the Poisson
stretch, and records that change only where the check changed them."""

from __future__ import annotations

import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tlp_tether_sim.analysis.design import design_checks
from tlp_tether_sim.model import Beam, Stepper, load_preset, static_equilibrium
from tlp_tether_sim.model.code_check import CodeCheck, collapse_pressures
from tlp_tether_sim.model.presets import PRESETS
from tlp_tether_sim.model.stepper import COLUMN, RECORD_COLUMNS
from tlp_tether_sim.model.statics import static_stretch_closed_form

RHO, G = 1025.0, 9.81
#: The record columns the code check changed on purpose or added; every other column of every
#: preset's record is bit for bit what it was before the check.
CHANGED = ("utilisation", "utilisation_von_mises", "utilisation_axial_bending",
           "min_wall_tension", "max_wall_tension")


def _von_mises(sz: float, sh: float, sr: float) -> float:
    """The three principal stresses' von Mises stress (no shear) [Pa]."""
    return math.sqrt(0.5 * ((sz - sh) ** 2 + (sh - sr) ** 2 + (sr - sz) ** 2))


def _hand_collapse(d: float, t: float, e: float, nu: float, fy: float, f0: float) -> float:
    """DNV-OS-F101 Sec. 5 D401: the root of (p - p_el)(p^2 - p_p^2) = p p_el p_p f0 D/t below
    min(p_el, p_p), here as the cubic's real roots by numpy."""
    p_el = 2 * e * (t / d) ** 3 / (1 - nu**2)
    p_p = 2 * fy * t / d
    k = p_el * p_p * f0 * d / t
    roots = np.roots([1.0, -p_el, -(p_p**2 + k), p_el * p_p**2])
    real = [r.real for r in roots if abs(r.imag) < 1e-6 * abs(r) and 0 < r.real <= min(p_el, p_p)]
    assert len(real) == 1
    return real[0]


def _hand_section(p, depth: float, inside: float, axial_eff: float, bending: float,
                  factors=(1.0, 1.0), functional_eff: float = 0.0):
    """Hoop, radial and the worse von Mises stress of a section at ``depth`` below the still
    water level, from its effective axial and bending stress, by the textbook formulas; with
    partial factors (g_f, g_e) the design stresses."""
    ro, ri = p.outer_diameter / 2, p.inner_diameter / 2
    pe = RHO * G * depth
    pi = inside
    ao, ai = math.pi * ro**2, math.pi * ri**2
    area = ao - ai
    g_f, g_e = factors
    hoop, radial, worst = {}, {}, 0.0
    for name, r in (("inner", ri), ("outer", ro)):
        sh = (pi * ri**2 - pe * ro**2) / (ro**2 - ri**2) + (pi - pe) * ri**2 * ro**2 / (
            (ro**2 - ri**2) * r**2)
        sr = (pi * ri**2 - pe * ro**2) / (ro**2 - ri**2) - (pi - pe) * ri**2 * ro**2 / (
            (ro**2 - ri**2) * r**2)
        hoop[name], radial[name] = sh, sr
        # the wall's axial stress: T_w / A = (T_e + p_i A_i - p_e A_e) / A
        wall = (pi * ai - pe * ao) / area
        sz = g_f * (functional_eff + wall) + g_e * (axial_eff - functional_eff)
        for sign in (1.0, -1.0):
            fibre = sz + sign * g_e * bending * r / ro
            worst = max(worst, _von_mises(fibre, g_f * sh, g_f * sr))
    return pe, pi, hoop, radial, worst


@pytest.mark.parametrize("flooded", [False, True])
def test_hoop_von_mises_and_collapse_against_hand_calculations(flooded):
    # tlp_tendon's section; the anchor 315 m below the still water level, 260 m below the top
    p = load_preset("tlp_tendon", flooded=flooded, nodes=26)
    check = CodeCheck.from_parameters(p)
    depth = p.still_water_level - 0.0
    inside = RHO * G * p.length if flooded else 0.0  # sealed: atmospheric, gauge 0
    axial, bending = 45.0e6, 12.0e6  # at the anchor [Pa]
    pe, pi, hoop, radial, worst = _hand_section(p, depth, inside, axial, bending)
    assert check.external[0] == pytest.approx(pe, rel=1e-12)          # 3.1674 MPa
    assert check.internal[0] == pytest.approx(pi, rel=1e-12)          # 0 or 2.6144 MPa
    assert check.hoop[:, 0] == pytest.approx([hoop["inner"], hoop["outer"]], rel=1e-6)
    assert check.radial[:, 0] == pytest.approx([radial["inner"], radial["outer"]], rel=1e-6)
    if not flooded:  # the figure: a compressive hoop stress of about 54 MPa
        assert hoop["inner"] == pytest.approx(-54.42e6, rel=1e-3)
    # Lamé's own checks: the bore and the outside carry their pressures, and the wall's hoop
    # force balances the pressures on half the tube (integral of sigma_h = p_i r_i - p_e r_o)
    assert radial["inner"] == pytest.approx(-pi, abs=1e-6 * pe)
    assert radial["outer"] == pytest.approx(-pe, rel=1e-9)
    ro, ri = p.outer_diameter / 2, p.inner_diameter / 2
    r = np.linspace(ri, ro, 20001)
    sh = ((pi * ri**2 - pe * ro**2) + (pi - pe) * ri**2 * ro**2 / r**2) / (ro**2 - ri**2)
    assert np.trapezoid(sh, r) == pytest.approx(pi * ri - pe * ro, rel=1e-6)
    axial_profile = np.full(p.nodes + 1, axial)
    bending_profile = np.full(p.nodes + 1, bending)
    mises = check.utilisation(axial_profile, bending_profile, collapse=False)[0]
    assert mises == pytest.approx(worst / (0.8 * p.yield_stress), rel=1e-6)
    # collapse: DNV-OS-F101's equation solved independently; working stress 0.7 p_c
    p_c = _hand_collapse(p.outer_diameter, p.wall_thickness, p.youngs_modulus, 0.3,
                         p.yield_stress, 0.005)
    assert check.collapse_pressure == pytest.approx(p_c, rel=1e-9)    # 11.016 MPa
    assert p_c / pe == pytest.approx(3.48, abs=0.01)  # "only four times the external pressure"
    collapse = (pe - pi) / (0.7 * p_c)
    combined = check.utilisation(axial_profile, bending_profile)[0]
    assert combined == pytest.approx(max(worst / (0.8 * p.yield_stress), collapse), rel=1e-6)
    # partial factors: the design stresses from gamma_F on the static (functional) state and
    # gamma_E on the rest, over f_y / (gamma_m gamma_SC); collapse gamma_m gamma_SC / p_c
    q = p.replace(check_format="partial_factor")
    part = CodeCheck.from_parameters(q)
    functional = (q.tension + (RHO * q.displaced_area - q.mass_per_length) * G
                  * (q.length - q.length / q.nodes / 2)) / q.area
    *_, worst_d = _hand_section(q, depth, inside, axial, bending, (1.1, 1.3), functional)
    allow = q.yield_stress / (1.15 * 1.14)
    got = part.utilisation(axial_profile, bending_profile, collapse=False)[0]
    assert got == pytest.approx(worst_d / allow, rel=1e-6)
    assert part.table[3, 0] == pytest.approx((pe - pi) * 1.15 * 1.14 / p_c, rel=1e-9)
    # damaged, partial factor: the accidental limit state, load factors 1
    alse = CodeCheck.from_parameters(q.replace(design_condition="damaged"))
    *_, worst_a = _hand_section(q, depth, inside, axial, bending, (1.0, 1.0), functional)
    assert alse.utilisation(axial_profile, bending_profile, collapse=False)[0] == pytest.approx(
        worst_a / allow, rel=1e-6)


def test_formats_and_conditions_pick_their_allowables_and_a_solid_rod_does_not_collapse():
    p = load_preset("tether")
    for condition, fraction in (("operating", 0.6), ("storm", 0.8), ("damaged", 1.0)):
        q = p.replace(design_condition=condition)
        assert q.allowable_stress == pytest.approx(fraction * p.yield_stress, rel=1e-15)
    assert p.replace(check_format="partial_factor").allowable_stress == pytest.approx(
        p.yield_stress / (1.15 * 1.14), rel=1e-15)
    rod = p.replace(inner_diameter=0.0)
    assert collapse_pressures(rod) == (math.inf, math.inf, math.inf)
    assert np.all(CodeCheck.from_parameters(rod).table[3] == 0.0)
    # without ovality the collapse pressure is the smaller of the elastic and plastic ones
    p_c, p_el, p_p = collapse_pressures(p.replace(ovality=0.0))
    assert p_c == min(p_el, p_p)


def test_the_utilisation_moves_no_faster_than_the_guard_assumes():
    # the guard bounds a change of utilisation by scale x the change of effective axial stress
    rng = np.random.default_rng(3)
    for changes in ({}, {"flooded": True}, {"check_format": "partial_factor"},
                    {"internal_pressure": 2.0e7}):
        c = CodeCheck.from_parameters(load_preset("tlp_tendon", nodes=20, **changes))
        axial = rng.normal(0.0, 80e6, size=(500, 21))
        bending = np.abs(rng.normal(0.0, 30e6, size=(500, 21)))
        step = rng.normal(0.0, 5e6, size=(500, 21))
        for a, b, d in zip(axial, bending, step):
            change = np.abs(c.utilisation(a + d, b) - c.utilisation(a, b))
            assert np.all(change <= c.scale * np.abs(d) * (1 + 1e-12) + 1e-15)


@pytest.mark.parametrize("flooded", [False, True])
def test_static_stretch_with_pressure_against_the_closed_form_integral(flooded):
    # the tether is under water over its whole length: p_e = rho g (d - x), linear
    p = load_preset("tether", flooded=flooded, internal_pressure=1.0e5, nodes=60)
    beam = Beam.from_parameters(p)
    ea, nu, length, swl = p.axial_stiffness, 0.3, p.length, p.still_water_level
    ao = math.pi / 4 * p.outer_diameter**2
    ai = math.pi / 4 * p.inner_diameter**2
    # u(L) = int_0^L [T_e / EA + ((1 - 2 nu) A_i p_i - (A_e - 2 nu A_o) p_e) / EA] dx
    steel = 7850.0 * (ao - ai) + (RHO * ai if flooded else 0.0)  # the contents' mass too
    w = (RHO * ao - steel) * G
    int_pe = RHO * G * (swl * length - length**2 / 2)
    int_pi = 1.0e5 * length + (RHO * G * length**2 / 2 if flooded else 0.0)
    hand = ((p.tension * length + w * length**2 / 2)
            + (1 - 2 * nu) * ai * int_pi - (ao - 2 * nu * ao) * int_pe) / ea
    q = static_equilibrium(beam, p.tension, pressure=True)
    assert q[-2] == pytest.approx(hand, rel=1e-9)
    exact = static_stretch_closed_form(beam, p.tension, pressure=True)
    assert exact[-1] == pytest.approx(hand, rel=1e-12)
    assert np.allclose(q[0::2], exact[1:], rtol=1e-9, atol=1e-15)
    plain = static_equilibrium(beam, p.tension)
    # sealed at 315 m: about 8 mm shorter than the effective tension says (of 21 cm)
    shorter = plain[-2] - q[-2]
    if not flooded:
        assert 0.006 < shorter < 0.010 and plain[-2] > 0.2


def test_static_stretch_with_pressure_converges_across_the_still_water_level():
    # the tether in 200 m of water: its top 70 m in air, p_e kinked inside one segment; the
    # pressure's part of the stretch (with less without) against the closed form's, O(h^2):
    # the still water level always halfway along a segment (190 m = 9.5, 28.5, 85.5 h)
    errors = []
    for n in (13, 39, 117):
        p = load_preset("tether", water_depth=200.0, nodes=n)
        beam = Beam.from_parameters(p)
        part = (static_equilibrium(beam, p.tension, pressure=True)[-2]
                - static_equilibrium(beam, p.tension)[-2])
        exact = (static_stretch_closed_form(beam, p.tension, pressure=True)[-1]
                 - static_stretch_closed_form(beam, p.tension)[-1])
        errors.append(abs(part - exact) / abs(exact))
    assert errors[-1] < 5e-5  # measured 2.8e-3, 3.1e-4, 3.4e-5
    assert errors[0] / errors[1] > 8.0 and errors[1] / errors[2] > 8.0  # h / 3: 9 times


def test_tlp_tendon_static_utilisation_with_and_without_pressure():
    # at rest, calm and without current: the static state. Without pressure the check is the
    # axial-plus-bending one; with it von Mises adds the hoop stress in quadrature, and the
    # collapse check (the sea's pressure 3.5 times below the collapse pressure) governs
    p = load_preset("tlp_tendon", significant_wave_height=0.0, current_speed=0.0)
    s = Stepper(p)
    rec = s.advance(steps=2)
    plain = rec.utilisation_axial_bending[-1]
    mises = rec.utilisation_von_mises[-1]
    combined = rec.utilisation[-1]
    # by hand at the anchor (its first segment's midpoint): sqrt(sigma_e^2 + 3 (b / r_i^2)^2)
    wet = (RHO * p.displaced_area - p.mass_per_length) * G
    sigma = (p.tension + wet * (p.length - p.length / p.nodes / 2)) / p.area
    ro, ri = p.outer_diameter / 2, p.inner_diameter / 2
    b = -RHO * G * p.still_water_level * ro**2 / (ro**2 - ri**2)
    assert mises == pytest.approx(math.sqrt(sigma**2 + 3 * b**2) / (0.8 * p.yield_stress),
                                  rel=1e-6)
    assert plain == pytest.approx(sigma / (0.8 * p.yield_stress), rel=1e-6)
    assert mises / plain == pytest.approx(1.444, abs=0.002)  # the issue: "about +45 %"
    assert combined == pytest.approx(s.code_check.table[3].max(), rel=1e-12)
    assert combined / plain == pytest.approx(2.60, abs=0.01)  # collapse: 0.411 against 0.158
    checks = design_checks(rec, p, x=s.beam.x)
    assert checks["utilisation"]["governing"] == "collapse"
    assert checks["utilisation"]["check_format"] == "working_stress"
    assert "API RP 2T" in checks["utilisation"]["basis"]
    # the least wall tension is the anchor's, T_e there less p_e A_e (2.5 MN)
    assert checks["tension"]["min_wall_n"] == pytest.approx(
        sigma * p.area - RHO * G * p.still_water_level * p.displaced_area, rel=1e-6)


def _records(name: str) -> dict[str, np.ndarray]:
    """Every preset's record of a short stormy run, by column."""
    p = load_preset(name, nodes=30)
    s = Stepper(p)
    steps = 150
    rec = s.advance(p.tension, steps=steps) if p.top_boundary == "force" else s.advance(
        steps=steps)
    return {c: np.asarray(rec)[:, i] for i, c in enumerate(RECORD_COLUMNS)}


@pytest.mark.parametrize("name", PRESETS)
def test_the_check_leaves_every_other_column_of_every_preset_alone(name):
    # the check's own parameters change the utilisation columns and nothing else
    base = _records(name)
    p = load_preset(name, nodes=30)
    for changes in ({"check_format": "partial_factor"}, {"internal_pressure": 3.0e6,
                                                         "ovality": 0.02},
                    {"design_condition": "operating", "poissons_ratio": 0.25}):
        s = Stepper(p.replace(**changes))
        rec = (s.advance(p.tension, steps=150) if p.top_boundary == "force"
               else s.advance(steps=150))
        for c in RECORD_COLUMNS:
            same = np.array_equal(base[c], np.asarray(rec)[:, COLUMN[c]])
            assert same or c in CHANGED, (name, changes, c)
    # the old figure is the total stress over the allowable
    assert np.array_equal(base["utilisation_axial_bending"],
                          base["max_total_stress"] / p.allowable_stress)
    assert np.all(base["utilisation"] >= base["utilisation_von_mises"])


REFERENCE = os.environ.get("TLP_REFERENCE_TREE")


@pytest.mark.skipif(not REFERENCE, reason="set TLP_REFERENCE_TREE to a checkout of the "
                                          "package before the code check")
@pytest.mark.parametrize("name", PRESETS)
def test_records_equal_the_reference_tree_except_the_check(name, tmp_path):
    # the same run by the package as it was (another checkout, its own process): every column
    # but the utilisation equal bit for bit; its utilisation is now utilisation_axial_bending
    script = ("import sys, numpy as np\n"
              "from tlp_tether_sim.model import load_preset, Stepper, RECORD_COLUMNS\n"
              f"p = load_preset({name!r}, nodes=30); s = Stepper(p)\n"
              "r = s.advance(p.tension, steps=150) if p.top_boundary == 'force' else "
              "s.advance(steps=150)\n"
              "np.savez(sys.argv[1], names=np.array(RECORD_COLUMNS), rows=np.asarray(r))\n")
    out = tmp_path / "reference.npz"
    env = dict(os.environ, PYTHONPATH=str(Path(REFERENCE).resolve()))
    subprocess.run([sys.executable, "-c", script, str(out)], check=True, env=env,
                   cwd=str(Path(REFERENCE).resolve()), timeout=900)
    ref = np.load(out)
    old = {str(c): ref["rows"][:, i] for i, c in enumerate(ref["names"])}
    new = _records(name)
    for c, values in old.items():
        if c == "utilisation":
            assert np.array_equal(values, new["utilisation_axial_bending"]), name
        else:
            assert np.array_equal(values, new[c]), (name, c)


def test_the_closed_form_collapse_pressure_is_brents_root_of_the_cubic():
    # DNV-OS-F101's (p_c - p_el)(p_c^2 - p_p^2) = p_c p_el p_p f_0 D / t, solved by Brent's
    # method (as the code did) against the closed form, over thin to thick walls and ovalities
    from scipy.optimize import brentq

    def brent(q):
        d, t = q.outer_diameter, q.wall_thickness
        p_el = 2.0 * q.youngs_modulus * (t / d) ** 3 / (1.0 - q.poissons_ratio**2)
        p_p = 2.0 * q.yield_stress * q.fabrication_factor * t / d
        k = p_el * p_p * q.ovality * d / t
        return brentq(lambda x: (x - p_el) * (x * x - p_p**2) - x * k, 0.0, min(p_el, p_p),
                      xtol=1e-300, rtol=1e-15), p_el, p_p

    for name in PRESETS:  # the presets' sections: to the last bit (their records rest on it)
        p = load_preset(name)
        if p.inner_diameter > 0.0:
            d, t = p.outer_diameter, p.wall_thickness
            p_el = 2.0 * p.youngs_modulus * (t / d) ** 3 / (1.0 - p.poissons_ratio**2)
            p_p = 2.0 * p.yield_stress * p.fabrication_factor * t / d
            upper, k = min(p_el, p_p), p_el * p_p * p.ovality * d / t
            x = brentq(lambda x: (x - p_el / upper) * (x * x - (p_p / upper) ** 2)
                       - x * k / upper**2, 0.0, 1.0, xtol=1e-15, rtol=1e-15)
            assert collapse_pressures(p)[0] == x * upper, name
    p = load_preset("tlp_tendon")
    rng = np.random.default_rng(5)
    worst = 0.0
    for _ in range(400):
        wall = p.outer_diameter * rng.uniform(0.005, 0.2)
        q = p.replace(inner_diameter=p.outer_diameter - 2.0 * wall,
                      ovality=rng.uniform(0.0005, 0.05), yield_stress=rng.uniform(2e8, 9e8))
        got, want = collapse_pressures(q), brent(q)
        assert got[1:] == pytest.approx(want[1:], rel=1e-15)
        assert got[0] < min(got[1], got[2])
        worst = max(worst, abs(got[0] - want[0]) / want[0])
    assert worst <= 1e-9, worst
