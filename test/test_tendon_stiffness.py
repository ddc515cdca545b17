"""The MIT/NREL TLP as published (its tendon preset and layout) and the tendons' 6x6 restoring of
a layout, against J. Jonkman's linearised tendon stiffness for that platform and against an
exact string model."""

from __future__ import annotations

import dataclasses
import json
import math

import numpy as np
import pytest

from tlp_tether_sim.cli import main
from tlp_tether_sim.model.beam import first_axial_omega
from tlp_tether_sim.model.coupled_platform import PLATFORM_COLUMNS
from tlp_tether_sim.model.hull import Hull
from tlp_tether_sim.model.layout import Layout
from tlp_tether_sim.model.presets import load_preset
from tlp_tether_sim.model.tendon_set import TendonSet
from tlp_tether_sim.model.tendon_stiffness import (METHODS, condensed_stiffness, fairlead,
                                                   layout_stiffness, rigid_body_stiffness,
                                                   spring_stiffness, static_stretch)

BENCHMARK = "mit_nrel_tlp_benchmark_layout.yaml"
HYBRID = "paper_tendon_mit_nrel_hull_layout.yaml"
#: J. Jonkman's tendon restoring of the MIT/NREL TLP (old NWTC HydroDyn, Source/UserLine.f90,
#: github.com/old-NWTC/HydroDyn commit 4f7269eb8e13b8b9728a0dc1f2d5bf2544fe2262, "Use these
#: values for the MIT/NREL TLP"), (surge, sway, heave, roll, pitch, yaw), N/m, N/rad, N m/rad
JONKMAN = {(0, 0): 197.7e3, (1, 1): 197.7e3, (2, 2): 79.09e6, (3, 3): 3.075e10,
           (4, 4): 3.075e10, (5, 5): 1.441e8, (0, 4): -9.468e6, (4, 0): -9.469e6,
           (1, 3): 9.468e6, (3, 1): 9.469e6}
#: MAP's solution of r-test's line (linux-gnu .MAP.sum, OpenFAST/r-test commit
#: 22aa3c82b9ab118be4d3c573ccd1acef2863af25): fairlead and anchor tension [N]
MAP_FAIRLEAD, MAP_ANCHOR = 3833338.091, 3680014.484


def test_the_tendon_preset_is_maps_line_at_maps_site():
    p = load_preset("mit_nrel_tlp_tendon")
    assert p.axial_stiffness == pytest.approx(1.5e9, rel=1e-9)            # MAP EA
    assert p.mass_per_length == pytest.approx(116.027, rel=1e-6)          # MAP MassDenInAir
    assert p.fluid_density * p.displaced_area == pytest.approx(12.984, rel=1e-4)  # FEA LDMassDen
    wet = (p.mass_per_length - p.fluid_density * p.displaced_area) * p.gravity
    assert wet == pytest.approx(1010.50, rel=1e-3)                        # MAP omega
    assert p.water_depth == 200.0 and p.anchor_height == 0.0 and p.length == 151.73
    # MAP's fairlead tension stretches the line to MAP's fairlead, 47.89 m below the surface,
    # and leaves MAP's anchor tension at the sea bed
    t = Layout.load(BENCHMARK).tendons[0]
    assert fairlead(t)[2] == pytest.approx(-47.89, abs=1e-3)
    assert p.tension - wet * p.length == pytest.approx(MAP_ANCHOR, rel=1e-4)
    assert p.tension == MAP_FAIRLEAD
    # MoorDyn's internal damping BA = 6e6 N s: the Kelvin-Voigt time constant BA / EA
    assert 2 * p.structural_damping_ratio / first_axial_omega(p) == pytest.approx(
        6e6 / 1.5e9, rel=1e-5)


def test_the_benchmark_layout_is_maps_eight_lines_under_the_benchmark_hull():
    layout = Layout.load(BENCHMARK)
    assert layout.coupled and layout.hull.name == "mit_nrel_tlp_hull.yaml"
    spokes = {(t.x, t.y) for t in layout.tendons}
    assert spokes == {(27.0, 0.0), (0.0, 27.0), (-27.0, 0.0), (0.0, -27.0)}
    assert len(layout.tendons) == 8 and all(t.params == layout.base for t in layout.tendons)
    hull = Hull.load(layout.hull)
    assert hull.water_depth == layout.base.water_depth
    assert {(h.x, h.y, h.z) for h in hull.tendons} == {(x, y, -47.89) for x, y in spokes}


@pytest.mark.parametrize("method", METHODS)
def test_the_benchmarks_6x6_is_jonkmans_within_1_percent(method):
    k = layout_stiffness(Layout.load(BENCHMARK), method)
    for (i, j), value in JONKMAN.items():
        assert k[i, j] == pytest.approx(value, rel=0.01), (i, j)
    # measured: surge, sway and yaw +0.17 to +0.19 % (the lateral stiffness over the unstretched
    # 151.73 m; Jonkman's is the mean tension over the stretched 152.11 m), heave -0.003 %,
    # roll and pitch +0.001 %
    assert k[0, 0] / JONKMAN[0, 0] - 1 == pytest.approx(0.0017, abs=5e-4)
    assert abs(k[2, 2] / JONKMAN[2, 2] - 1) < 1e-4 and abs(k[4, 4] / JONKMAN[4, 4] - 1) < 1e-4
    others = np.ones((6, 6), bool)
    for i, j in JONKMAN:
        others[i, j] = False
    assert np.all(np.abs(k[others]) < 1e-9 * np.abs(k).max())  # symmetric layout: nothing else


def test_each_entry_against_its_closed_form():
    layout = Layout.load(BENCHMARK)
    p = layout.base
    k = layout_stiffness(layout)
    axial, lateral = spring_stiffness(p)
    z = fairlead(layout.tendons[0])[2]
    assert k[2, 2] == pytest.approx(8 * p.axial_stiffness / p.length, rel=1e-12)
    assert k[0, 0] == pytest.approx(8 * lateral[0, 0], rel=1e-12)
    assert k[0, 4] == pytest.approx(k[0, 0] * z, rel=1e-12)
    assert k[1, 3] == pytest.approx(-k[1, 1] * z, rel=1e-12)
    assert k[5, 5] == pytest.approx(k[0, 0] * 27.0**2, rel=1e-12)
    # pitch: the four bow and stern tendons' EA/L x^2, every tendon's pendulum z^2 and the -T z
    # of its tension's turned lever arm
    pitch = 4 * axial * 27.0**2 + 8 * lateral[0, 0] * z**2 - 8 * p.tension * z
    assert k[4, 4] == pytest.approx(pitch, rel=1e-12)
    # the string's lateral stiffness with a tension falling linearly from the fairlead's to
    # the anchor's: 1 / integral ds / T = the logarithmic mean of the two over L (within
    # 0.015 % of their mean: the tension varies by 4 % along the line)
    top, bottom = p.tension, p.tension - (p.mass_per_length - p.fluid_density
                                          * p.displaced_area) * p.gravity * p.length
    assert lateral[0, 0] == pytest.approx((top - bottom) / math.log(top / bottom) / p.length,
                                          rel=1e-7)
    assert lateral[0, 0] == pytest.approx(0.5 * (top + bottom) / p.length, rel=2e-4)


def test_the_discrete_tendon_condenses_to_the_springs_when_pinned():
    p = load_preset("mit_nrel_tlp_tendon")
    axial, lateral, stretch = condensed_stiffness(p)
    springs_axial, springs_lateral = spring_stiffness(p)
    assert axial == pytest.approx(springs_axial, rel=1e-9)       # finite differences: exact
    assert stretch == pytest.approx(static_stretch(p), rel=1e-9)
    assert lateral[0, 0] == pytest.approx(springs_lateral[0, 0], rel=1e-6)
    assert abs(lateral[0, 1]) < 1e-6 * lateral[0, 0] * p.length   # pinned: no moment
    # the hybrid's stiff steel tendon with its flex joints (100 kN m/deg at both ends) is a
    # beam: its bending adds 1 % to the lateral stiffness, and couples offset and rotation
    q = load_preset("tlp_tendon")
    _, beam, _ = condensed_stiffness(q)
    ratio = beam[0, 0] / spring_stiffness(q)[1][0, 0]
    assert 1.005 < ratio < 1.02 and beam[0, 1] < 0.0


def _with_bending(p, factor: float):
    """``p`` with its EI times ``factor`` at the same steel area (so EA and the mass per length
    stay): EI is proportional to (Do^2 - Di^2) (Do^2 + Di^2)."""
    total = factor * (p.outer_diameter**2 + p.inner_diameter**2)
    area = p.outer_diameter**2 - p.inner_diameter**2
    return p.replace(outer_diameter=math.sqrt(0.5 * (total + area)),
                     inner_diameter=math.sqrt(0.5 * (total - area)))


def test_the_tubes_bending_matters_little_to_the_platforms_stiffness():
    layout = Layout.load(BENCHMARK)
    p = layout.base

    def stiffness(q):
        moved = dataclasses.replace(layout, tendons=tuple(
            dataclasses.replace(t, params=q) for t in layout.tendons))
        return layout_stiffness(moved, "finite_differences")

    chosen = stiffness(p)
    # the least EI of this area, the solid bar (EI / 2.5), and ten times the tube's
    solid = p.replace(inner_diameter=0.0, outer_diameter=math.sqrt(p.outer_diameter**2
                                                                   - p.inner_diameter**2))
    assert solid.bending_stiffness == pytest.approx(p.bending_stiffness / 2.547, rel=1e-3)
    for q in (solid, _with_bending(p, 10.0)):
        assert q.mass_per_length == pytest.approx(p.mass_per_length, rel=1e-12)
        assert q.axial_stiffness == pytest.approx(p.axial_stiffness, rel=1e-12)
        np.testing.assert_allclose(stiffness(q), chosen, rtol=1e-6, atol=1e-6 * chosen[0, 0])
    # were the ends clamped instead of pinned, the tube's EI would add 0.78 % to the surge,
    # sway and yaw stiffness and 0.1 % to roll and pitch
    clamped = stiffness(p.replace(base_spring_stiffness=math.inf, top_spring_stiffness=math.inf))
    change = np.diag(clamped) / np.diag(chosen) - 1.0
    assert 0.005 < change[0] < 0.01 and change[2] == pytest.approx(0.0, abs=1e-9)
    assert 0.0005 < change[4] < 0.002


@pytest.mark.parametrize("x,y,z", [(27.0, 0.0, -47.89), (-12.0, 31.0, -55.0), (5.0, -8.0, -20.0)])
def test_the_rigid_body_terms_against_an_exact_weightless_string(x, y, z):
    # a straight elastic string from its anchor straight below to the fairlead, T = T0 + k_a
    # (l - l0) along it, on the platform at the rotated fairlead: force and moment about the
    # moving reference point, differentiated numerically (central differences). Its lateral
    # stiffness is T0 / l0 and it has no joint.
    t0, ka, depth = 3.8e6, 9.9e6, 200.0
    r = np.array([x, y, z])
    anchor = np.array([x, y, -depth])
    l0 = z + depth

    def load(q):
        rot = q[3:]
        angle = np.linalg.norm(rot)
        arm = r.copy()
        if angle > 0:  # Rodrigues: the exact rotation of the lever arm
            e = rot / angle
            arm = (r * math.cos(angle) + np.cross(e, r) * math.sin(angle)
                   + e * (e @ r) * (1 - math.cos(angle)))
        chord = q[:3] + arm - anchor
        length = np.linalg.norm(chord)
        force = -(t0 + ka * (length - l0)) * chord / length
        return np.concatenate([force, np.cross(arm, force)])

    h = 1e-6
    numeric = np.zeros((6, 6))
    for j in range(6):
        dq = np.zeros(6)
        dq[j] = h
        numeric[:, j] = -(load(dq) - load(-dq)) / (2 * h)
    lateral = np.array([[t0 / l0, 0.0], [0.0, 0.0]])
    k = rigid_body_stiffness(r, ka, lateral, t0)
    np.testing.assert_allclose(k, numeric, rtol=1e-5, atol=1e-5 * ka * 10)
    # the dead vertical load's yaw-roll and yaw-pitch terms, on one side of the diagonal only
    assert k[3, 5] - k[5, 3] == pytest.approx(t0 * x, rel=1e-9, abs=1e-3)
    assert k[4, 5] - k[5, 4] == pytest.approx(t0 * y, rel=1e-9, abs=1e-3)


def test_modes_prints_the_6x6_and_keeps_its_periods(capsys):
    assert main(["modes", "--layout", BENCHMARK, "--json"]) == 0
    report = json.loads(capsys.readouterr().out)["platform"]
    table = report["tendon_stiffness_6x6"]
    assert table["dofs"] == ["surge", "sway", "heave", "roll", "pitch", "yaw"]
    np.testing.assert_allclose(table["springs"], layout_stiffness(Layout.load(BENCHMARK)),
                               rtol=1e-12)
    assert list(report["platform_periods_s"]) == table["dofs"]
    assert report["platform_periods_s"]["surge"] == pytest.approx(66.07, abs=0.01)
    assert report["platform_periods_s"]["heave"] == pytest.approx(2.236, abs=0.001)
    assert report["platform_periods_s"]["pitch"] == pytest.approx(3.796, abs=0.001)
    assert main(["modes", "--layout", BENCHMARK]) == 0
    out = capsys.readouterr().out
    assert "surge  period 66.07 s" in out and "tendons' 6x6 stiffness" in out
    assert " 1.9804e+05 " in out and " 3.0750e+10 " in out


def test_modes_linearises_about_the_static_tensions_when_asked(capsys):
    assert main(["modes", "--layout", BENCHMARK, "--pretension", "static", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)["platform"]
    assert report["pretension_basis"] == "static"
    tensions = np.array(list(report["tendon_tensions_n"].values()))
    # the hull's excess buoyancy over the nominal pull, less what its water plane takes
    assert tensions == pytest.approx(3.91394e6, rel=1e-5)
    assert report["pretension_n"] == pytest.approx(tensions.sum(), rel=1e-12)
    periods = report["platform_periods_s"]
    assert periods["yaw"] == pytest.approx(10.681, abs=0.001)
    assert periods["surge"] == pytest.approx(65.38, abs=0.01)
    k = np.array(report["tendon_stiffness_6x6"]["springs"])
    nominal = layout_stiffness(Layout.load(BENCHMARK))
    # the geometric stiffness grows with the tension, the axial springs do not
    assert k[0, 0] / nominal[0, 0] == pytest.approx(tensions[0] / 3.833e6, rel=2e-3)
    assert k[2, 2] == pytest.approx(nominal[2, 2], rel=1e-12)
    assert main(["modes", "--layout", BENCHMARK, "--pretension", "mean"]) == 2
    assert "--pretension 'mean'; allowed: nominal, static" in capsys.readouterr().err


def test_the_coupled_benchmark_floats_where_its_tendons_balance_the_hull():
    # r-test's lines carry 30.67 MN, this package's hull displaces 31.33 MN more than it
    # weighs: at rest the platform rises until the tendons' stretch and the water plane take
    # the difference
    calm = dict(significant_wave_height=0.0, current_speed=0.0, ramp_time=0.0, nodes=20)
    tendons = TendonSet(Layout.load(BENCHMARK, calm))
    c = tendons.coupled
    p = tendons.layout.base
    spring = 8 * p.axial_stiffness / p.length + c.hull.hydrostatic_stiffness()[2, 2]
    rise = (c.modes.excess_buoyancy - c.modes.pretension) / spring
    assert rise == pytest.approx(0.00815, abs=5e-5)
    assert c.static_position[2] == pytest.approx(rise, rel=0.01)
    assert abs(c.static_position[0]) < 1e-9 and abs(c.static_position[4]) < 1e-9
    result = tendons.advance(200)
    heave = result.platform[:, PLATFORM_COLUMNS.index("heave")]
    assert np.abs(heave - c.static_position[2]).max() < 1e-6


@pytest.mark.parametrize("name", [BENCHMARK, HYBRID])
def test_the_planar_block_is_the_coupled_platforms_but_for_the_stretch(name):
    # surge, heave and pitch of the 6x6 against the coupled hull's of the same springs
    # (model/hull.py with coupled_platform.layout_tendons), whose lever arm is the connector's
    # unstretched height: the two differ in surge-pitch by the static stretch over that depth
    # (0.38 m in 48.27 m for the benchmark: 0.8 %) and in pitch by 0.06 % (the -T z and the
    # pendulum's z^2)
    from tlp_tether_sim.model.coupled_platform import layout_tendons

    layout = Layout.load(name)
    hull = Hull.load(layout.hull).moored_by(layout_tendons(layout), "")
    planar = layout_stiffness(layout)[np.ix_([0, 2, 4], [0, 2, 4])]
    coupled = hull.tendon_stiffness()[np.ix_([0, 2, 4], [0, 2, 4])]
    t = layout.tendons[0]
    lever = fairlead(t)[2] / t.connector_height
    np.testing.assert_allclose(np.diag(planar)[:2], np.diag(coupled)[:2], rtol=1e-12)
    assert planar[0, 2] == pytest.approx(coupled[0, 2] * lever, rel=1e-12)
    assert planar[2, 2] == pytest.approx(coupled[2, 2], rel=1e-3)
    assert 1.0 - lever == pytest.approx(static_stretch(t.params) / -t.connector_height,
                                        rel=1e-9)
