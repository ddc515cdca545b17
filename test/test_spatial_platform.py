"""The coupled platform in six degrees of freedom on tendons in 3-D: its free decays at the
periods of its linear modes, the symmetry of an oblique sea, and heading 0 as the planar
coupled step."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from tlp_tether_sim.cli import main
from tlp_tether_sim.model.coupled_platform import (PLATFORM_COLUMNS, PLATFORM_DOFS,
                                                    platform_modes, static_tensions)
from tlp_tether_sim.model.hull import Hull
from tlp_tether_sim.model.layout import Layout
from tlp_tether_sim.model.rigid_motion import FIRST_ORDER, SECOND_ORDER
from tlp_tether_sim.model.presets import resolve_config_file
from tlp_tether_sim.model.stepper import COLUMN, RECORD_COLUMNS
from tlp_tether_sim.model.tendon_set import TendonSet
from periods import mean_period

#: The MIT/NREL TLP as published: eight tendons on four spokes 27 m from the centre.
BENCHMARK = "mit_nrel_tlp_benchmark_layout.yaml"
CALM = dict(significant_wave_height=0.0, current_speed=0.0, ramp_time=0.0, nodes=10,
            tendon_model="spatial")
#: Columns only a tendon in 3-D fills.
OUT_OF_PLANE = ("tip_out_of_plane_displacement", "top_force_y", "base_rotation_out_of_plane",
                "top_rotation_out_of_plane", "base_moment_out_of_plane")


def test_spatial_tendons_make_every_degree_of_freedom_active():
    tendons = TendonSet(Layout.load(BENCHMARK, CALM))
    assert tendons.coupled.dims == 3 and {s.dims for s in tendons.steppers} == {3}
    assert list(tendons.coupled.active) == list(range(6))
    planar = TendonSet(Layout.load(BENCHMARK, {**CALM, "tendon_model": "auto"}))
    assert list(planar.coupled.active) == [0, 2, 4]
    with pytest.raises(ValueError, match="sway need tendons in 3-D"):
        planar.displace_platform(sway=0.1)


def pretensioned(changes: dict) -> Layout:
    """The benchmark layout with every tendon's tension its share of the hull's excess
    buoyancy: the static equilibrium is then the neutral position. (The layout's own tendons
    carry MAP's 3.833 MN, 2.2 % less than this hull's excess buoyancy over eight: the coupled
    hull settles where they carry it, and its surge, sway and yaw restoring, the tendons'
    tension over their length, is 2.2 % stiffer than `modes --layout` computes with the
    nominal tension, its periods 1.1 % shorter.)"""
    layout = Layout.load(BENCHMARK, changes)
    share = Hull.load(layout.hull).excess_buoyancy / len(layout.tendons)
    return Layout.load(BENCHMARK, {**changes, "tension": share})


@pytest.mark.parametrize("dof, offset, steps", [("yaw", 1e-3, 2500), ("sway", 0.5, 8000)])
def test_free_decay_at_the_period_of_the_linear_modes(dof, offset, steps):
    # the benchmark hull displaced at rest in calm water, tendons in 3-D: yaw (10.8 s, the
    # connectors move across their spokes, every tendon bends out of its x-z plane) and sway
    # (66 s, the port and starboard tendons bend in y) ring at the period `modes --layout`
    # gives for these tendons (their dynamic top stiffness, the same N), 1 %
    tendons = TendonSet(pretensioned(CALM))
    tendons.displace_platform(**{dof: offset})
    result = tendons.advance(steps)
    j = PLATFORM_DOFS.index(dof)
    motion = result.platform[:, PLATFORM_COLUMNS.index(dof)]
    assert np.abs(motion).max() > 0.5 * offset
    period = mean_period(result.platform[:, 0], motion)[0]
    assert period == pytest.approx(tendons.coupled.modes.periods[j], rel=0.01)
    w = np.abs(np.stack([r.tip_out_of_plane_displacement for r in result.tendons.values()]))
    assert w.max() > 0.0  # the tendons do move out of their planes
    if dof == "sway":  # the axisymmetric hull on its symmetric layout: the planar surge's
        planar = TendonSet(pretensioned({**CALM, "tendon_model": "auto"}))
        planar.displace_platform(surge=offset)
        surge = planar.advance(steps).platform.surge
        assert np.abs(motion - surge).max() <= 1e-9 * offset


@pytest.mark.parametrize("dof, offset, steps", [("yaw", 1e-3, 2500), ("heave", 0.01, 1000)])
def test_free_decay_of_the_layout_as_published_rings_at_the_static_tension_period(dof, offset,
                                                                                  steps):
    # the benchmark's own tendons (MAP's 3.833 MN, not pretensioned to the hull): the hull
    # settles 8 mm up where they carry 3.914 MN each, and rings at the periods linearised
    # about those tensions (platform_modes(pretension='static')), 0.5 %; about the nominal
    # tension the yaw period is 1.1 % long (measured: static -0.004 %, nominal -1.06 % in yaw;
    # heave, EA/L, +0.025 % either way)
    layout = Layout.load(BENCHMARK, CALM)
    hull = Hull.load(layout.hull)
    tendons = TendonSet(layout)
    settled = np.array([s.tension for s in tendons.steppers])
    assert static_tensions(hull, layout) == pytest.approx(settled, rel=1e-9)
    assert settled / layout.base.tension - 1.0 == pytest.approx(0.0211, abs=5e-4)
    tendons.displace_platform(**{dof: offset})
    result = tendons.advance(steps)
    j = PLATFORM_DOFS.index(dof)
    motion = result.platform[:, PLATFORM_COLUMNS.index(dof)] - tendons.coupled.static_position[j]
    period = mean_period(result.platform[:, 0], motion)[0]
    static = platform_modes(hull, layout, pretension="static").periods[j]
    assert period == pytest.approx(static, rel=0.005)
    nominal = platform_modes(hull, layout).periods[j]
    if dof == "yaw":  # the nominal tension's prediction misses it
        assert abs(period / nominal - 1.0) > 0.01


#: Heading 45 deg: the mirror in the line y = x maps the sea, the hull and the layout onto
#: themselves, the bow tendons onto the port ones, the stern onto the starboard, surge onto
#: sway and pitch onto minus roll. With the connectors' first-order kinematics only rounding
#: breaks it (the order of sums, cos 45 deg against sin 45 deg: measured 1e-15 on the tension
#: statistics, 1.2e-14 on sway against surge).
MIRRORED = 1e-9
#: With the second-order kinematics (the default) the fixed-axis roll-pitch-yaw angles break
#: it at second order: R = Rz Ry Rx mirrored is Rz Rx Ry, so the mirrored motion's angles
#: differ by products like roll x pitch (B_x holds roll pitch y, B_y no roll pitch x). Measured
#: 5.5e-5 on the tensions' std, 1.2e-4 of the pitch on roll + pitch.
SECOND_ORDER_MIRRORED = 1e-3


@pytest.fixture(scope="module", params=[FIRST_ORDER, SECOND_ORDER])
def oblique_run(request):
    layout = Layout.load(BENCHMARK, {"nodes": 10, "wave_heading": 45.0,
                                     "current_heading": 45.0})
    tendons = TendonSet(layout, kinematics=request.param)
    tolerance = MIRRORED if request.param == FIRST_ORDER else SECOND_ORDER_MIRRORED
    return tendons, tendons.advance(3000), tolerance


def test_heading_45_loads_the_tendons_symmetric_about_it_alike(oblique_run):
    # the benchmark in Hs 6 m waves and a 0.5 m/s current both towards 45 deg, 60 s (the
    # statistics over the last 40 s, after the 20 s build-up)
    tendons, result, tolerance = oblique_run
    assert tendons.coupled.dims == 3  # auto: an oblique sea
    t = result.tendons
    for a, b in (("bow_1", "port_1"), ("stern_1", "starboard_1"), ("bow_2", "port_2")):
        ta, tb = t[a].tension[1000:], t[b].tension[1000:]
        assert np.std(ta) > 1e5  # the sea loads them (N)
        assert np.std(tb) == pytest.approx(np.std(ta), rel=tolerance), (a, b)
        assert tb.max() == pytest.approx(ta.max(), rel=tolerance)
    p = result.platform
    assert np.abs(p.sway - p.surge).max() <= tolerance * np.abs(p.surge).max()
    assert np.abs(p.roll + p.pitch).max() <= tolerance * np.abs(p.pitch).max()
    # the up-wave and down-wave tendons, not mirror images, differ (by 2 % here)
    assert abs(np.std(t["stern_1"].tension[1000:]) / np.std(t["bow_1"].tension[1000:])
               - 1.0) > 0.01


#: Rotating the layout and the sea together, connectors' first-order kinematics: only rounding
#: differs (the phases k (x cos b + y sin b) and every projection summed in another order).
#: Measured on the run below: 1.9e-11 on the tensions' std, 4.7e-11 on the tips' transverse
#: resultant, 1.4e-8 on the max of the tops' horizontal force (a resultant about 1 % of the
#: tension: the rounding of the tension, T x slope, amplified a hundred times).
ROTATED = 1e-7
#: With the second-order kinematics (the default) the fixed-axis roll-pitch-yaw angles break
#: it at second order, as for the mirror above: Rz(a) Rz(psi) Ry(theta) Rx(phi) Rz(-a) is not
#: Rz(psi) Ry(theta') Rx(phi') with the turned (phi', theta'), the two differing by products
#: like roll x pitch. Measured 1.5e-5 on the tensions' std, 1.8e-4 on the max of the tops'
#: horizontal force, 2.0e-4 on the max of the tips' transverse resultant.
SECOND_ORDER_ROTATED = 1e-3


def turned(angle: float, changes: dict) -> Layout:
    """The benchmark layout with every tendon (anchor and fairlead: each anchor is straight
    below its fairlead) turned by ``angle`` [deg] about z, and the sea (waves, spreading and
    current) turned with it."""
    layout = Layout.load(BENCHMARK, {**changes, "wave_heading": angle, "current_heading": angle})
    c, s = np.cos(np.radians(angle)), np.sin(np.radians(angle))
    return dataclasses.replace(layout, tendons=tuple(
        dataclasses.replace(t, x=c * t.x - s * t.y, y=s * t.x + c * t.y)
        for t in layout.tendons))


@pytest.mark.parametrize("kinematics, tolerance", [(FIRST_ORDER, ROTATED),
                                                   (SECOND_ORDER, SECOND_ORDER_ROTATED)])
def test_turning_the_layout_and_the_sea_together_changes_no_tendons_statistics(kinematics,
                                                                              tolerance):
    # the benchmark (strip-theory hull: one column on the axis, equal roll and pitch
    # inertia, so nothing of it depends on the heading) in its Hs 6 m cos-2s sea and 0.5 m/s
    # current, once as published (heading 0) and once with everything turned 30 deg about
    # z; 50 s, the statistics after the 20 s build-up. Tendons in 3-D both times
    changes = {"nodes": 10, "tendon_model": "spatial", "spreading": "cos2s"}
    runs = [TendonSet(turned(angle, changes), kinematics=kinematics).advance(2500).tendons
            for angle in (0.0, 30.0)]
    late = slice(1000, None)
    for name in runs[0]:
        a, b = (r[name] for r in runs)

        def signals(r):
            return {"tension": r.tension,
                    "tip transverse": np.hypot(r.tip_transverse_displacement,
                                               r.tip_out_of_plane_displacement),
                    "top horizontal force": np.hypot(r.top_force_x, r.top_force_y)}
        sa, sb = signals(a), signals(b)
        assert np.std(sa["tension"][late]) > 1e5  # the sea loads them [N]
        for what in sa:
            for stat in (np.std, np.max):
                x, y = stat(sa[what][late]), stat(sb[what][late])
                assert y == pytest.approx(x, rel=tolerance), (name, what, stat.__name__)


#: 3-D kernels against the planar ones on one case (as test_spatial.ROUNDING).
ROUNDING = 1e-9


def test_heading_0_on_spatial_tendons_is_the_planar_coupled_step():
    # the six-degree-of-freedom step with all six active on tendons in 3-D against the planar
    # step (surge, heave, pitch) on planar tendons, in the benchmark's head sea and current:
    # every record to ROUNDING of its column's largest, w, sway, roll and yaw at rest exactly
    runs = {}
    for model in ("auto", "spatial"):
        tendons = TendonSet(Layout.load(BENCHMARK, {"nodes": 10, "tendon_model": model}))
        runs[model] = tendons, tendons.advance(1500)
    (planar, a), (spatial, b) = runs["auto"], runs["spatial"]
    assert list(spatial.coupled.active) == list(range(6))
    assert list(planar.coupled.active) == [0, 2, 4]
    for name in ("sway", "roll", "yaw"):
        assert not np.any(getattr(b.platform, name)), name
        assert not np.any(getattr(b.platform, f"{name}_velocity")), name
    for name in PLATFORM_COLUMNS:
        x, y = getattr(a.platform, name), getattr(b.platform, name)
        assert np.abs(x - y).max() <= ROUNDING * max(np.abs(x).max(), 1e-300), name
    for tendon in a.tendons:
        ra, rb = a.tendons[tendon], b.tendons[tendon]
        for name in OUT_OF_PLANE:
            assert not np.any(rb[:, COLUMN[name]]), (tendon, name)
        for name in RECORD_COLUMNS:
            x, y = ra[:, COLUMN[name]], rb[:, COLUMN[name]]
            assert np.abs(x - y).max() <= ROUNDING * max(np.abs(x).max(), 1e-300), (tendon,
                                                                                     name)
    for s in spatial.steppers:
        assert not np.any(s.q[2::3])


def test_the_layout_command_takes_a_heading_and_the_yaml_keys_offline(tmp_path, capsys):
    def run(*args):
        assert main(["layout", *args, "--nodes", "8", "--duration", "1"]) == 0
        return capsys.readouterr().out

    text = run(BENCHMARK, "--heading", "30")
    for dof in PLATFORM_DOFS:  # every degree of freedom moves and is reported
        assert f"  {dof:<6} mean" in text
    # the same from the YAML: a base parameter file with the keys, a layout naming it
    base = tmp_path / "oblique_tendon.yaml"
    base.write_text(resolve_config_file("mit_nrel_tlp_tendon.yaml").read_text().replace(
        "  ros__parameters:\n", "  ros__parameters:\n    wave_heading: 30.0\n"
        "    tendon_model: spatial\n"))
    layout = tmp_path / "oblique_layout.yaml"
    layout.write_text(resolve_config_file(BENCHMARK).read_text().replace(
        "base: mit_nrel_tlp_tendon", f"base: {base}"))
    assert Layout.load(layout).base.wave_heading == 30.0
    assert run(str(layout)) == text.replace(BENCHMARK, str(layout))
