"""A tendon lost: the break, the release, the damaged statics and the redistribution transient."""

import json
import math

import numpy as np
import pytest
from scipy.linalg import eigh

from tlp_tether_sim.assess import layout_storm
from tlp_tether_sim.cli import main
from tlp_tether_sim.layout_run import run_layout
from tlp_tether_sim.model import ParameterError
from tlp_tether_sim.model.damaged import damaged_condition, failure_report
from tlp_tether_sim.model.failure import RELEASE_TIME, Failure, parse_failure, read_failures
from tlp_tether_sim.model.hull import Hull
from tlp_tether_sim.model.layout import Layout
from tlp_tether_sim.model.rigid_motion import FIRST_ORDER
from tlp_tether_sim.model.stepper import COLUMN
from tlp_tether_sim.model.tendon_set import TendonSet
from tlp_tether_sim.model.tendon_stiffness import layout_stiffness

BENCHMARK = "mit_nrel_tlp_benchmark_layout.yaml"
CALM = {"significant_wave_height": 0.0, "current_speed": 0.0}
#: the break of the calm-water run [s], and its length (a half period of the damaged surge,
#: 71 s, and a hundred heave periods)
BREAK, DURATION = 2.0, 60.0


@pytest.mark.parametrize("text, message", [
    ("bow_1", "expected NAME@TIME"), ("bow_1@soon", "'soon' is not a number"),
    ("bow_1@-3", "time = -3.0 is outside [0, inf) s"), ("bow_1@>0", "tension = 0.0 is outside"),
    ("bow_1@inf", "not finite")])
def test_bad_failures_are_refused_with_the_text(text, message):
    with pytest.raises(ParameterError) as err:
        parse_failure(text)
    assert message in str(err.value)


def test_failures_parse_and_read():
    assert parse_failure("bow_1@12.5") == Failure("bow_1", time=12.5)
    assert parse_failure("stern_2@>8e6") == Failure("stern_2", tension=8e6)
    assert parse_failure("stern_2@>8e6").label == "stern_2@>8e+06"
    got = read_failures([{"tendon": "a", "time": 3}, {"tendon": "b", "tension": 5e6,
                                                       "release_time": 0.5}], "here", "ab")
    assert got == (Failure("a", time=3.0), Failure("b", tension=5e6, release_time=0.5))
    for entries, message in [
            ([{"tendon": "c", "time": 1}], "tendon 'c' is not in the layout"),
            ([{"tendon": "a", "time": 1}, {"tendon": "a", "time": 2}], "fails twice"),
            ([{"tendon": "a", "time": 1, "tension": 2}], "not both"),
            ([{"tendon": "a"}], "not neither"),
            ([{"tendon": "a", "time": 1, "when": 2}], "unknown key(s) when"),
            ([{"tendon": "a", "time": 1, "release_time": 99}], "release_time = 99.0 is outside"),
            ({"tendon": "a"}, "'failures' must be a list")]:
        with pytest.raises(ParameterError) as err:
            read_failures(entries, "here", "ab")
        assert message in str(err.value) and "here" in str(err.value)


def test_a_prescribed_layout_refuses_failures(tmp_path):
    path = tmp_path / "layout.yaml"
    path.write_text("base: tether\nfailures: [{tendon: a, time: 1}]\n"
                    "tendons: [{name: a, x: 0, y: 0}]\n", encoding="utf-8")
    with pytest.raises(ParameterError, match="failures need platform coupled"):
        Layout.load(path)


@pytest.fixture(scope="module")
def calm():
    """The benchmark in calm water, bow_1 lost at BREAK: the set, its records, the damaged
    condition (second-order kinematics, as the run)."""
    layout = Layout.load(BENCHMARK, CALM)
    tendons = TendonSet(layout, failures=(Failure("bow_1", time=BREAK),))
    block = tendons.advance(int(round(DURATION / layout.base.time_step)))
    records = {n: np.asarray(r) for n, r in block.tendons.items()}
    return layout, tendons, records, block.platform, damaged_condition(layout, ("bow_1",))


def test_damaged_statics_are_the_linear_prediction_and_balance_the_buoyancy():
    """The coupled static equilibrium without bow_1 (nonlinear: each tendon's own static shape
    under its connector) against dxi = K_d^-1 dF from the damaged layout's stiffness, with the
    first-order connector kinematics of that stiffness, to 1 %; the remaining tendons' pull
    against the hull's net buoyancy there, to 1 N."""
    layout = Layout.load(BENCHMARK, CALM)
    d = damaged_condition(layout, ("bow_1",), FIRST_ORDER)
    for k in (0, 2, 4):  # surge, heave, pitch (planar tendons)
        assert d.offset[k] == pytest.approx(d.linear_offset[k], rel=0.01)
    assert abs(d.offset[2]) > 0.05 and abs(d.offset[4]) > 3e-3  # a real offset
    assert abs(d.vertical_sum - d.net_buoyancy) <= 1.0
    assert "bow_1" not in d.tensions and len(d.tensions) == 7
    assert d.tensions["bow_2"] > 1.5 * d.intact_tensions["bow_2"]  # its spoke's twin


def test_two_tendons_lost_settle_where_the_first_order_stiffness_converges_slowly():
    """Without bow_1 and stern_1 the hybrid's statics converge linearly (0.36 a step): they
    settle (13 iterations; 10 were allowed, and the node's damaged statics failed)."""
    layout = Layout.load("paper_tendon_mit_nrel_hull_layout.yaml", {"nodes": 10})
    d = damaged_condition(layout, ("bow_1", "stern_1"))
    assert math.isclose(d.vertical_sum, d.net_buoyancy, abs_tol=2.0)
    assert d.offset[0] < -0.1  # aft, as without bow_1 alone


def test_a_port_tendon_leaves_its_roll_moment_unanswered():
    """Planar tendons: a port tendon's loss moves the platform in heave only, and its roll
    moment T y is reported as not solved."""
    d = damaged_condition(Layout.load(BENCHMARK, CALM), ("port_1",), FIRST_ORDER)
    t = d.intact_tensions["port_1"]
    assert d.unbalanced[3] == pytest.approx(27.0 * t, rel=1e-6)  # r x (0, 0, T): roll y T
    assert d.offset[2] == pytest.approx(d.linear_offset[2], rel=0.01)
    assert d.offset[0] == d.offset[4] == 0.0


def test_the_release_is_linear_and_the_broken_tendon_frozen(calm):
    layout, tendons, records, _, _ = calm
    dt = layout.base.time_step
    r = records["bow_1"]
    time, tension = r[:, COLUMN["time"]], r[:, COLUMN["tension"]]
    at = int(round(BREAK / dt)) - 1  # the row ending at the break
    broken_at, t_break = tendons.broken["bow_1"]
    assert broken_at == pytest.approx(BREAK) and t_break == pytest.approx(tension[at], rel=1e-12)
    k = np.arange(1, 8)
    expected = t_break * np.clip(1.0 - k * dt / RELEASE_TIME, 0.0, None)
    np.testing.assert_allclose(tension[at + k], expected, rtol=1e-12, atol=1e-6)
    np.testing.assert_allclose(r[at + k, COLUMN["top_force_z"]], -expected, rtol=1e-12,
                               atol=1e-6)
    assert np.all(np.isnan(r[at + 1:, COLUMN["utilisation"]]))
    assert np.all(np.isfinite(r[:at + 1, COLUMN["utilisation"]]))
    np.testing.assert_allclose(time[at + 1:], BREAK + dt * np.arange(1, len(time) - at),
                               rtol=1e-12)
    assert "bow_1" in tendons.broken and len(tendons.broken) == 1


def _modal_tension_shares(layout: Layout, lost: str, force: np.ndarray) -> dict[str, np.ndarray]:
    """Each remaining tendon's static tension change per mode of the damaged platform (surge,
    heave, pitch; springs, quasi-static tendons): the axial stiffness EA / L times its
    connector's vertical move heave - x pitch in mode j's static response to ``force``."""
    damaged = layout.without(lost)
    hull = Hull.load(layout.hull)
    a = np.array([0, 2, 4])
    k = (hull.hydrostatic_stiffness() + layout_stiffness(damaged, "springs"))[np.ix_(a, a)]
    m = (hull.mass_matrix() + hull.added_mass())[np.ix_(a, a)]
    w2, phi = eigh(k, m)  # phi^T m phi = I, phi^T k phi = diag(w2)
    static = phi * (phi.T @ force[a] / w2)[None, :]  # column j: mode j's static response
    return {t.name: t.params.axial_stiffness / t.params.length * (static[1] - t.x * static[2])
            for t in damaged.tendons}


def test_calm_water_redistribution_peaks_within_the_step_bound(calm):
    """The sudden loss (0.1 s release against a 2.4 s damaged heave) of an undamped linear
    system: each mode's response to a step is at most twice its static one. A tendon whose
    modes all pull it the same way (bow_2, port, starboard) peaks between 1 and 2 times its
    damaged static rise; the stern tendons, whose static change is the difference of the
    heave's rise and the pitch's drop, overshoot further, bounded by twice the sum of the
    modes' shares (5 % for the tendons' own dynamics)."""
    layout, tendons, records, platform, d = calm
    report = failure_report(tendons, records, d)
    shares = _modal_tension_shares(layout, "bow_1", d.lost_force)
    same_sign = []
    for name, r in report["remaining"].items():
        rise = d.tensions[name] - d.intact_tensions[name]
        assert np.sum(shares[name]) == pytest.approx(rise, rel=0.02)  # the linear statics
        peak_rise = r["peak_tension_n"] - d.intact_tensions[name]
        assert abs(peak_rise) <= 1.05 * 2.0 * np.sum(np.abs(shares[name]))
        if np.all(shares[name] * rise >= 0.0):
            same_sign.append(name)
            assert 1.0 <= r["dynamic_over_static_rise"] <= 2.0, (name, r)
    assert sorted(same_sign) == ["bow_2", "port_1", "port_2", "starboard_1", "starboard_2"]
    assert report["failures"][0]["broken_at_s"] == pytest.approx(BREAK)
    # the platform's heave and pitch ring about the damaged equilibrium
    late = platform.time > DURATION - 10.0
    assert np.mean(platform.heave[late]) == pytest.approx(d.position[2], rel=0.05)
    assert np.mean(platform.pitch[late]) == pytest.approx(d.position[4], rel=0.05)


def test_an_overload_breaks_the_next_tendon(calm):
    """bow_2, left alone on its spoke, breaks when its tension first passes 6.5 MN: at the
    end of the step that passes it."""
    layout, _, first, _, _ = calm
    tendons = TendonSet(layout, failures=(Failure("bow_1", time=BREAK),
                                          Failure("bow_2", tension=6.5e6)))
    records = tendons.advance(int(round(4.0 / layout.base.time_step))).tendons
    when, tension = tendons.broken["bow_2"]
    r = first["bow_2"]  # the same run until bow_2 breaks
    above = int(np.argmax(r[:, COLUMN["tension"]] > 6.5e6))
    assert when == pytest.approx(r[above, COLUMN["time"]], abs=1e-9)
    assert tension == r[above, COLUMN["tension"]] and r[above - 1, COLUMN["tension"]] <= 6.5e6
    np.testing.assert_array_equal(records["bow_2"][:above + 1], r[:above + 1])
    assert np.isnan(records["bow_2"][above + 1, COLUMN["utilisation"]])


def test_a_failure_not_yet_due_changes_nothing():
    """Armed failures (a time after the run, a tension never reached) leave every record
    identical to the intact layout's, bit for bit."""
    layout = Layout.load(BENCHMARK)
    steps = 100
    intact = TendonSet(layout).advance(steps)
    armed = TendonSet(layout, failures=(Failure("bow_1", time=1e3),
                                        Failure("stern_1", tension=1e9))).advance(steps)
    for name in layout.names:
        np.testing.assert_array_equal(armed.tendons[name], intact.tendons[name])
    np.testing.assert_array_equal(armed.platform, intact.platform)
    np.testing.assert_array_equal(armed.summary, intact.summary)


def test_layout_cli_reports_the_failure_as_json(capsys):
    code = main(["layout", BENCHMARK, "--set", "significant_wave_height=0", "--set",
                 "current_speed=0", "--duration", "3", "--fail", "bow_1@1", "--json"])
    out = json.loads(capsys.readouterr().out)
    assert code == 0 and out["completed"]
    assert out["failures"] == [{"tendon": "bow_1", "given": "bow_1@1", "release_time_s": 0.1,
                                "broken_at_s": pytest.approx(1.0),
                                "tension_at_break_n": pytest.approx(3.914e6, rel=1e-3)}]
    assert out["damaged"]["lost"] == ["bow_1"] and set(out["remaining"]) == set(
        Layout.load(BENCHMARK).names) - {"bow_1"}
    r = out["remaining"]["bow_2"]
    assert r["peak_over_damaged_static"] == pytest.approx(
        r["peak_tension_n"] / r["damaged_static_tension_n"])
    assert out["tendons"]["bow_1"]["min_tension_n"] == 0.0


def test_layout_cli_refuses_an_unknown_tendon(capsys):
    assert main(["layout", BENCHMARK, "--duration", "1", "--fail", "bow_9@1"]) != 0
    assert "--fail: tendon 'bow_9' is not in the layout" in capsys.readouterr().err


def test_modes_without_gives_the_damaged_condition(capsys):
    assert main(["modes", "--layout", BENCHMARK, "--without", "bow_1", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)["platform"]
    assert out["tendons"] == 7 and out["damaged"]["lost"] == ["bow_1"]
    d = out["damaged"]
    assert d["periods_s"] == pytest.approx(out["platform_periods_s"], rel=1e-9)
    assert d["periods_s"]["pitch"] > d["intact_periods_s"]["pitch"]  # less pitch stiffness
    assert math.isclose(d["remaining_vertical_pull_n"], d["net_buoyancy_n"], abs_tol=1.0)


def _storm(out, *extra: str) -> dict:
    """``assess storm --layout`` of the benchmark: three short storms in this process."""
    assert main(["assess", "storm", "--layout", BENCHMARK, "--duration", "6", "--seeds", "3",
                 "--workers", "1", "--out", str(out), *extra]) == 0
    return json.loads((out / "storm.json").read_text())


def test_assess_storm_without_gives_the_damaged_condition_extremes(tmp_path, capsys):
    damaged = _storm(tmp_path / "damaged", "--without", "bow_1")
    intact = layout_storm(BENCHMARK, changes={}, duration=6.0, seeds=3, percentile=0.9,
                          workers=1)  # the same storms on the intact layout
    names = Layout.load(BENCHMARK).names
    assert [t["name"] for t in intact["tendons"]] == list(names)
    assert [t["name"] for t in damaged["tendons"]] == [n for n in names if n != "bow_1"]
    # the damaged condition is checked as one (API RP 2T: one tendon removed)
    assert (damaged["design_condition"], intact["design_condition"]) == ("damaged", "storm")
    assert damaged["without"] == ["bow_1"] and "damaged" not in intact
    # each sample is the extreme of that seed's run, made here on its own
    run = run_layout(Layout.load(BENCHMARK, {"wave_seed": 2, "design_condition": "damaged"})
                     .without("bow_1"), 6.0)
    rows = np.vstack([b.tendons["bow_2"] for b in run.blocks])
    bow2 = {t["name"]: t for t in damaged["tendons"]}["bow_2"]
    assert bow2["max_effective_tension"]["samples"][1] == rows[:, COLUMN[
        "max_effective_tension"]].max()
    assert bow2["max_utilisation"]["samples"][1] == rows[:, COLUMN["utilisation"]].max()
    # bow_2 carries most of bow_1's share: above its intact extremes in every storm, and it
    # governs the damaged platform's tension
    intact_bow2 = {t["name"]: t for t in intact["tendons"]}["bow_2"]
    rise = (damaged["damaged"]["static_tension_n"]["bow_2"]
            - damaged["damaged"]["intact_static_tension_n"]["bow_2"])
    assert rise > 0.3e6
    for a, b in zip(bow2["max_effective_tension"]["samples"],
                    intact_bow2["max_effective_tension"]["samples"]):
        assert a - b > 0.5 * rise
    assert damaged["governing_tendon"]["max_effective_tension"] == "bow_2"
    assert damaged["platform"]["max_horizontal_offset"]["mpm"] > 0.0
    text = (tmp_path / "damaged" / "storm.md").read_text()
    assert "damaged, without bow_1" in text and "Damaged statics without bow_1" in text


@pytest.mark.parametrize("extra, message", [
    (["--without", "bow_1"], "--without bow_1: needs --layout"),
    (["--layout", BENCHMARK, "--without", "bow_9"], "tendon(s) 'bow_9' not in layout"),
    (["--layout", BENCHMARK, "--config", "config/tether.yaml"], "give one"),
])
def test_assess_storm_refuses_a_damaged_condition_it_cannot_run(tmp_path, capsys, extra,
                                                                message):
    out = tmp_path / "storm"
    assert main(["assess", "storm", "--duration", "5", "--seeds", "3", "--out", str(out),
                 *extra]) == 2
    err = capsys.readouterr().err
    assert message in err and len(err.strip().splitlines()) == 1
    assert not out.exists()  # refused before anything was written
