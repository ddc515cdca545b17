"""The coupled platform (``platform: coupled``): a rigid hull moved by the sea and held by the
tendons it steps with, against the platform's own linear modes, its frequency-domain response and
its statics."""

from __future__ import annotations

import dataclasses
import json
import math

import numpy as np
import pytest
import yaml

from tlp_tether_sim.model.coupled_platform import (PLATFORM_COLUMNS, PLATFORM_DOFS,
                                                   dynamic_stiffness, layout_tendons,
                                                   platform_modes, tendon_lateral_stiffness)
from tlp_tether_sim.model.hull import PLANAR, Hull, coupled_modes
from tlp_tether_sim.model.layout import Layout
from tlp_tether_sim.model.presets import config_dir, load_preset
from tlp_tether_sim.model.statics import static_axial_force
from tlp_tether_sim.model.tendon_set import TendonSet
from tlp_tether_sim.model.waves import WaveField, wavenumber
from periods import mean_period

#: the paper's tendons under the MIT/NREL hull (the layout these tests were written for)
HYBRID = "paper_tendon_mit_nrel_hull_layout.yaml"

CALM = dict(significant_wave_height=0.0, current_speed=0.0, ramp_time=0.0, nodes=20)


def test_layout_picks_the_platform_and_refuses_a_coupled_one_without_a_hull(tmp_path):
    coupled = Layout.load(HYBRID)
    assert coupled.coupled and coupled.hull.name == "mit_nrel_tlp_hull.yaml"
    assert not Layout.load(HYBRID, platform="prescribed").coupled
    path = tmp_path / "bare.yaml"
    path.write_text("base: tlp_tendon\nplatform: coupled\ntendons: [{name: a, x: 0, y: 0}]\n")
    with pytest.raises(Exception, match="platform coupled needs 'hull'"):
        Layout.load(path)
    path.write_text("base: tether\nplatform: coupled\nhull: mit_nrel_tlp_hull.yaml\n"
                    "tendons: [{name: a, x: 0, y: 0}]\n")
    with pytest.raises(Exception, match="needs top_boundary motion"):
        Layout.load(path)
    path.write_text("base: tlp_tendon\nplatform: floating\ntendons: [{name: a, x: 0, y: 0}]\n")
    with pytest.raises(Exception, match="platform = 'floating'; allowed: prescribed, coupled"):
        Layout.load(path)


def test_modes_of_the_platform_and_the_tendons_share():
    layout = Layout.load(HYBRID)
    hull = Hull.load(layout.hull)
    m = platform_modes(hull, layout)
    p = layout.base
    # the tendons carry the hull's excess buoyancy exactly (the preset's tension is a share)
    assert m.pretension == pytest.approx(m.excess_buoyancy, rel=1e-9)
    # the string's lateral stiffness with its own static tension, between T_bottom / L and
    # T_top / L
    k = tendon_lateral_stiffness(p)
    ends = static_axial_force(p, np.array([0.0, p.length])) / p.length
    assert ends.min() < k < ends.max()
    # heave: mass and added mass over 8 EA / L (hand formula, massless tendons)
    mass = hull.mass_matrix() + hull.added_mass()
    heave = 2 * math.pi * math.sqrt(mass[2, 2] / (8 * p.axial_stiffness / p.length
                                                  + hull.hydrostatic_stiffness()[2, 2]))
    assert m.massless_periods[2] == pytest.approx(heave, rel=2e-3)  # the pitch coupling
    # surge: the pendulum 8 k against mass, added mass and (with inertia) a third of the
    # tendons' transverse mass (surge and pitch couple: the mode is mostly surge)
    surge = 2 * math.pi * math.sqrt(mass[0, 0] / (8 * k))
    assert m.massless_periods[0] == pytest.approx(surge, rel=0.01)
    assert m.periods[0] > m.massless_periods[0] and m.periods[2] > m.massless_periods[2]
    assert m.tendon_share[0] == m.tendon_share[1] == m.tendon_share[5] == 1.0  # no hydrostatic
    assert 0.99 < m.tendon_share[2] < 1.0 and 0.99 < m.tendon_share[4] < 1.0


@pytest.mark.parametrize("dof, offset, steps", [("surge", 1.0, 15000), ("heave", 1e-3, 1000)])
def test_free_decay_at_the_periods_of_modes(dof, offset, steps):
    # surge 85 s, heave 0.85 s: the time domain (tendons as beams, hull drag) against the
    # linear modes with each tendon's quasi-static inertia (a third of its mass): both modes
    # lie far below the tendons' own in that direction
    tendons = TendonSet(Layout.load(HYBRID, CALM))
    tendons.displace_platform(**{dof: offset})
    result = tendons.advance(steps)
    j = PLATFORM_DOFS.index(dof)
    motion = result.platform[:, PLATFORM_COLUMNS.index(dof)]
    period, crossings = mean_period(result.platform[:, 0], motion)
    assert crossings >= 3
    assert period == pytest.approx(tendons.coupled.modes.periods[j], rel=0.01)
    # and not at the massless tendons' period (the check can tell the two apart)
    assert abs(period / tendons.coupled.modes.massless_periods[j] - 1.0) > 0.015
    # it decays (hull drag, no energy from nowhere) but little over these few periods
    swing = np.abs(motion[-steps // 5:] - tendons.coupled.static_position[j]).max()
    assert 0.5 * offset < swing <= 1.001 * offset


def test_static_position_balances_the_current_drag_and_the_run_stays_there():
    # calm sea, 0.5 m/s current: the hull is pushed down-current, the tendons' pendulum holds
    # it; started there (each tendon in its static shape) the platform does not move
    changes = {**CALM, "current_speed": 0.5}
    tendons = TendonSet(Layout.load(HYBRID, changes))
    c = tendons.coupled
    surge, heave = c.static_position[0], c.static_position[2]
    current = c._current[:c.body.strip_z.size]
    drag = (c.body.strip_drag * np.abs(current) * current).sum()
    k = 8 * tendon_lateral_stiffness(tendons.layout.base)
    assert surge == pytest.approx(drag / k, rel=0.02)  # the pendulum, to first order
    assert heave < 0.0  # set down
    result = tendons.advance(500)
    assert np.abs(result.platform[:, PLATFORM_COLUMNS.index("surge")] - surge).max() < 1e-5
    assert np.abs(result.platform[:, PLATFORM_COLUMNS.index("heave")] - heave).max() < 1e-6
    assert all(s.iterations == s.steps for s in tendons.steppers)  # one Newton iteration


def test_a_single_wave_moves_the_platform_by_its_frequency_domain_response(tmp_path,
                                                                         monkeypatch):
    # linear check: a 0.1 m, 6.3 s wave (the second-order set-down stays below 1 % of the
    # heave); the hull without drag (the frequency domain has only linearised drag); the
    # hull's own RAOs from model/hull.py with the same tendons (stiffness, the string's
    # lateral stiffness, a third of their mass) as an independent computation. Tolerance 3 %:
    # the time domain's radiation damping is the value at each mode's own frequency, the
    # tendons are beams there and springs here. (Near the tendons' own transverse modes,
    # 0.65 and 1.44 rad/s, the two differ by 13-46 %: the springs know no resonance)
    hull_data = yaml.safe_load((config_dir() / "mit_nrel_tlp_hull.yaml").read_text())
    hull_data["drag_coefficient"] = 0.0
    hull_file = tmp_path / "hull.yaml"
    hull_file.write_text(yaml.safe_dump(hull_data))
    layout_data = yaml.safe_load((config_dir() / HYBRID).read_text())
    layout_data["hull"] = str(hull_file)
    layout_file = tmp_path / "layout.yaml"
    layout_file.write_text(yaml.safe_dump(layout_data))
    omega, amplitude = 1.0, 0.1
    p = load_preset("tlp_tendon")
    one = WaveField(np.array([omega]), wavenumber(np.array([omega]), p.water_depth),
                    np.array([amplitude]), np.array([0.3]), p.water_depth, 2.0, 1)
    monkeypatch.setattr(WaveField, "from_parameters", classmethod(lambda cls, params: one))
    layout = Layout.load(layout_file, {"current_speed": 0.0, "ramp_time": 20.0, "nodes": 20})
    tendons = TendonSet(layout)
    result = tendons.advance(int(200.0 / p.time_step))
    t = result.platform[:, 0]
    motion = result.platform[:, [PLATFORM_COLUMNS.index(d) for d in ("surge", "heave", "pitch")]]
    late = t > 100.0
    # least squares on the wave's frequency, the surge mode's (its build-up leaves it ringing),
    # their sum and difference (the set-down of the two surges together heaves at those) and
    # a constant
    slow = 2 * math.pi / tendons.coupled.modes.periods[0]
    basis = np.column_stack([f(w * t) for w in (omega, slow, omega - slow, omega + slow)
                             for f in (np.cos, np.sin)] + [np.ones_like(t)])[late]
    fitted = np.linalg.lstsq(basis, motion[late], rcond=None)[0]
    time_domain = np.hypot(fitted[0], fitted[1])  # (3,)
    moored = Hull.load(hull_file).moored_by(layout_tendons(layout), "")
    rao = np.abs(moored.response(np.array([omega]))[0, PLANAR])
    np.testing.assert_allclose(time_domain, amplitude * rao, rtol=0.03)


def test_modes_command_reports_the_platform(capsys):
    from tlp_tether_sim.cli import main

    assert main(["modes", "--layout", HYBRID, "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    platform = report["platform"]
    layout = Layout.load(HYBRID)
    expected = platform_modes(Hull.load(layout.hull), layout)
    assert platform["platform_periods_s"]["heave"] == pytest.approx(expected.periods[2])
    assert platform["tendon_share_of_restoring"]["surge"] == 1.0
    assert report["nodes"] == layout.base.nodes
    assert main(["modes", "--layout", HYBRID]) == 0
    text = capsys.readouterr().out
    assert "surge  period" in text and "tendons' share of the restoring" in text


def test_coupled_layout_command_writes_the_platform_motion(tmp_path, capsys):
    import csv

    from tlp_tether_sim.cli import main

    out = tmp_path / "run"
    assert main(["layout", "--duration", "2", "--nodes", "10", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "(coupled platform)" in text and "static offset" in text and "surge  mean" in text
    rows = list(csv.reader(open(out / "platform.csv")))
    assert rows[0][:7] == ["time [s]", "surge [m]", "sway [m]", "heave [m]", "roll [rad]",
                           "pitch [rad]", "yaw [rad]"]
    assert len(rows) == 101
    assert main(["layout", "--duration", "2", "--nodes", "10", "--platform", "prescribed",
                 "--out", str(tmp_path / "rigid")]) == 0
    assert "(motion top, rao)" in capsys.readouterr().out
    assert not (tmp_path / "rigid" / "platform.csv").exists()


def test_hull_tendon_inertia_and_lateral_stiffness_enter_the_hulls_modes():
    hull = Hull.load(config_dir() / "mit_nrel_tlp_hull.yaml")
    t = hull.tendons[0]
    heavy = dataclasses.replace(t, mass=(1e6, 0.0))
    soft = dataclasses.replace(t, lateral=0.5 * t.tension / t.length)
    base = hull.natural_periods()
    assert np.all(hull.moored_by((heavy,) + hull.tendons[1:], "").tendon_inertia()[2, 2] == 1e6)
    assert hull.moored_by((heavy,) + hull.tendons[1:], "").modes()[0][2] > hull.modes()[0][2]
    assert hull.moored_by((soft,) + hull.tendons[1:], "").modes()[0][0] > hull.modes()[0][0]
    np.testing.assert_allclose(np.sort(hull.modes()[0])[::-1], base)


def test_coupled_tendons_at_the_same_x_respond_alike_and_fore_and_aft_differ():
    result = TendonSet(Layout.load(HYBRID, {"nodes": 10})).advance(1500)
    t = result.tendons
    np.testing.assert_array_equal(t["port_1"], t["starboard_2"])  # both at x = 0
    np.testing.assert_array_equal(t["bow_1"], t["bow_2"])  # one fairlead
    # the platform's pitch heaves bow and stern in opposite directions about the mean
    bow = t["bow_1"].tension - t["port_1"].tension
    stern = t["stern_1"].tension - t["port_1"].tension
    assert np.corrcoef(bow, stern)[0, 1] < -0.9
    assert result.platform.shape == (1500, len(PLATFORM_COLUMNS))


def test_modes_of_an_asymmetric_layout_are_named_by_energy_and_are_fixed_points(tmp_path):
    """One 200 m tendon among 260 m ones (its connector 60 m deeper) couples sway, roll and
    yaw: the mode dominated by yaw in radians was named roll by its largest component (metres
    and radians mixed), and the yaw period's fixed point was lost between the two names."""
    spokes = [{"name": f"t{i}", "x": x, "y": y} for i, (x, y) in
              enumerate([(27.0, 0.0), (-27.0, 0.0), (0.0, 27.0), (0.0, -27.0)])]
    spokes[0]["overrides"] = {"length": 200.0}
    path = tmp_path / "spokes.yaml"
    path.write_text(yaml.safe_dump({"name": "spokes", "base": "tlp_tendon", "platform": "coupled",
                                    "hull": "mit_nrel_tlp_hull.yaml", "tendons": spokes}))
    layout = Layout.load(path, {"tension": 7.833e6, "nodes": 20})
    hull = Hull.load(layout.hull)
    modes = platform_modes(hull, layout)
    assert np.all(np.isfinite(modes.periods)), modes.periods
    mass = hull.mass_matrix() + hull.added_mass()
    for j in range(6):  # each period a fixed point: the mode named j at its own frequency
        w = 2.0 * math.pi / modes.periods[j]
        periods, shapes = coupled_modes(mass, hull.hydrostatic_stiffness()
                                        + dynamic_stiffness(layout, w, {}))
        assert periods[j] == pytest.approx(modes.periods[j], rel=1e-6), PLATFORM_DOFS[j]
        energy = shapes[:, j] ** 2 * np.diag(mass)
        assert np.argmax(energy) == j, (PLATFORM_DOFS[j], energy / energy.sum())
    # yaw: the tendons' lateral springs T/L at r = 27 m against the hull's yaw inertia, with
    # the tendons' mass (a third of it quasi-statically) lengthening it
    assert 12.0 < modes.quasi_static_periods[5] < modes.periods[5] < 20.0
