"""The whole TLP: a layout of tendons at their own places in the sea, stepped together."""

import math
from pathlib import Path

import numpy as np
import pytest

from tlp_tether_sim.model import ParameterError, Stepper, WaveField, load_preset
from tlp_tether_sim.model.layout import Layout
from tlp_tether_sim.model.motion import HarmonicMotion, connector_states
from tlp_tether_sim.model.presets import config_dir
from tlp_tether_sim.model.tendon_set import TendonSet

#: the paper's tendons under the MIT/NREL hull (the layout these tests were written for)
HYBRID = "paper_tendon_mit_nrel_hull_layout.yaml"


def write(tmp_path, text: str):
    path = tmp_path / "layout.yaml"
    path.write_text(text, encoding="utf-8")
    return path


@pytest.mark.parametrize("tendons, message", [
    ("[{name: a, x: 1.0, y: 0.0}, {name: a, x: 2.0, y: 0.0}]", "duplicate name 'a'"),
    ("[{name: a, x: 1.0, y: 0.0, overrides: {lenght: 200.0}}]", "unknown override(s) lenght"),
    ("[{name: a, x: 1.0, y: 0.0, overrides: {wave_seed: 3}}]", "wave_seed cannot differ"),
    ("[{name: a, x: 1.0, y: 0.0, overrides: {time_step: 0.01}}]", "time_step cannot differ"),
    ("[{name: a, x: 1.0, y: 0.0, overrides: {wave_directions: 5}}]",
     "wave_directions cannot differ"),
    ("[{name: a, x: .nan, y: 0.0}]", "x = nan is outside"),
    ("[{name: a, x: 1.0, y: 900.0}]", "y = 900.0 is outside [-500, 500] m"),
    ("[{name: a, x: one, y: 0.0}]", "x must be a number [m], got 'one'"),
    ("[{name: a, y: 0.0}]", "x must be a number [m], got None"),
    ("[{name: Bow-1, x: 1.0, y: 0.0}]", "name must match"),
    ("[{name: a, x: 1.0, y: 0.0, z: 3.0}]", "unknown key(s) z"),
    ("[{name: a, x: 1.0, y: 0.0, overrides: {tension: -1.0}}]", "tendon 1 ('a'): "),
    ("[]", "'tendons' must be a non-empty list"),
])
def test_layout_errors_name_the_tendon_and_the_problem(tmp_path, tendons, message):
    path = write(tmp_path, f"base: tether\ntendons: {tendons}\n")
    with pytest.raises(ParameterError) as err:
        Layout.load(path)
    assert message in str(err.value) and str(path) in str(err.value)


def test_unknown_layout_key_and_base_are_refused(tmp_path):
    with pytest.raises(ParameterError, match="unknown key.*tendon_list"):
        Layout.load(write(tmp_path, "tendon_list: []\n"))
    with pytest.raises(ParameterError, match="base 'no_such_preset'"):
        Layout.load(write(tmp_path, "base: no_such_preset\ntendons: [{name: a, x: 0, y: 0}]\n"))


def test_the_hybrid_layout_has_the_benchmark_platforms_fairleads():
    layout = Layout.load(HYBRID)
    assert len(layout.tendons) == 8 and len(set(layout.names)) == 8
    radius = {round(math.hypot(t.x, t.y), 9) for t in layout.tendons}
    assert radius == {27.0}  # MAP: fairleads 27 m from the centre
    assert sorted({(t.x, t.y) for t in layout.tendons}) == [
        (-27.0, 0.0), (0.0, -27.0), (0.0, 27.0), (27.0, 0.0)]  # two tendons per spoke
    # read from the layout file's folder (config/), where it is
    assert Path(layout.base.rao_file) == config_dir() / "mit_nrel_tlp_rao_origin.yaml"
    assert all(t.connector_height == pytest.approx(-55.0) for t in layout.tendons)


def test_an_override_changes_one_tendon_only(tmp_path):
    two = Layout.load(fore_and_aft(tmp_path))
    assert two.tendons[0].params.nodes == 30 and two.tendons[1].params.nodes == 120
    assert two.tendons[0].params.replace(nodes=120) == two.tendons[1].params


def fore_and_aft(tmp_path):
    """A layout of two tlp_tendon tendons, at x = +27 m (30 nodes) and -27 m."""
    path = tmp_path / "two.yaml"
    path.write_text("base: tlp_tendon\nplatform_rao: mit_nrel_tlp_rao_origin.yaml\ntendons:\n"
                    "  - {name: a, x: 27.0, y: 0.0, overrides: {nodes: 30}}\n"
                    "  - {name: b, x: -27.0, y: 0.0}\n", encoding="utf-8")
    return path


def test_connector_follows_the_rigid_platform():
    motion = HarmonicMotion((1.5, 0.2, 0.01), (0.3, 0.5, 0.7), (0.0, 1.0, 2.0))
    t = np.linspace(0.0, 20.0, 11)
    states = motion.states(t)
    c = connector_states(states, 27.0, -55.0)
    theta = states[:, 2, :]
    np.testing.assert_allclose(c[:, 0, :], states[:, 0, :] - 55.0 * theta, rtol=0, atol=1e-15)
    np.testing.assert_allclose(c[:, 1, :], states[:, 1, :] - 27.0 * theta, rtol=0, atol=1e-15)
    np.testing.assert_array_equal(c[:, 2, :], theta)


def test_a_tendon_sees_the_sea_at_its_own_x():
    p = load_preset("tlp_tendon", nodes=12)
    x = 27.0
    rec = Stepper(p, wave_offset=x).advance(steps=1500)
    sea = WaveField.from_parameters(p)
    t = rec.time
    from tlp_tether_sim.model import kernels
    ramp = np.array([kernels.ramp_factor(v, p.ramp_time) for v in t])
    # a long-crested sea towards +x: a cos(omega t - k x - phi)
    expected = ramp * (sea.amplitude * np.cos(np.outer(t, sea.omega) - sea.k * x
                                               - sea.phase)).sum(axis=1)
    np.testing.assert_allclose(rec.wave_elevation, expected, rtol=0, atol=1e-9)


def small_layout(nodes: int = 12):
    return Layout.load(HYBRID, {"nodes": nodes}, platform="prescribed")


def test_every_tendon_of_a_set_equals_the_tendon_alone_under_the_same_top_and_sea():
    layout = small_layout()
    steps = 600
    together = TendonSet(layout)
    drives = together.drives(steps)
    records = together.advance(steps)
    seas = [s.unit.sea for s in together.steppers]  # one copy of the depth factors, own phases
    assert all(sea.hor_left is seas[0].hor_left and sea.ver_right is seas[0].ver_right
               for sea in seas)
    assert len({sea.phase.tobytes() for sea in seas}) == len({t.x for t in layout.tendons}) > 1
    for tendon, drive in zip(layout.tendons, drives):
        alone = Stepper(tendon.params, wave_offset=tendon.x)
        alone.reset(motion=together.drives_at(np.zeros(1))[layout.tendons.index(tendon)][0])
        rec = alone.advance(motion=drive[:, 1:])
        np.testing.assert_array_equal(records.tendons[tendon.name], rec)
    # the force-driven paper tether: one tendon of a layout is the single simulator
    p = load_preset("tether", nodes=14, significant_wave_height=8.0)
    one = TendonSet(Layout.single(p)).advance(500).tendons["tendon"]
    np.testing.assert_array_equal(one, Stepper(p).advance(p.tension, steps=500))


def test_tendons_at_the_same_x_respond_alike_and_the_summary_finds_the_most_loaded():
    result = TendonSet(small_layout()).advance(1500)
    t = result.tendons
    np.testing.assert_array_equal(t["port_1"], t["starboard_2"])  # both at x = 0
    np.testing.assert_array_equal(t["bow_1"], t["bow_2"])
    assert np.abs(t["bow_1"].tension - t["stern_1"].tension).max() > 1e5  # x matters
    util = np.stack([r.utilisation for r in t.values()])
    tension = np.stack([r.tension for r in t.values()])
    np.testing.assert_array_equal(result.summary[:, 1], util.argmax(axis=0))
    np.testing.assert_array_equal(result.summary[:, 2], util.max(axis=0))
    np.testing.assert_array_equal(result.summary[:, 3], tension.min(axis=0))


def test_pitch_heaves_fore_and_aft_tendons_in_opposite_directions(tmp_path):
    # calm sea, a slow pitch of the platform: the bow connector heaves by -x theta, the stern by
    # +x theta, so their tension changes are equal and opposite (EA/L times it, quasi-static);
    # both connectors surge alike (z theta), whose second-order set-down is the same for both
    amplitude, omega, x = 0.002, 2 * math.pi / 60.0, 27.0
    # (the linear axial law: the swing, EA/L x theta = 4 MN, takes the stern's tension down to
    # the tension-only law's transition, P_E = 330 kN for tlp_tendon)
    base = dict(significant_wave_height=0.0, motion_source="harmonic", current_speed=0.0,
                pitch_amplitude=amplitude, pitch_frequency=omega, ramp_time=0.0,
                axial_law="linear")
    layout = Layout.load(fore_and_aft(tmp_path), {**base, "nodes": 20})
    layout = Layout(layout.name, "", layout.base, tuple(
        type(t)(t.name, t.x, t.y, layout.base) for t in layout.tendons))  # both at 20 nodes
    result = TendonSet(layout).advance(1500)
    p = layout.base
    bow = result.tendons["a"].tension - p.tension
    stern = result.tendons["b"].tension - p.tension
    swing = np.abs(bow).max()
    assert swing == pytest.approx(p.axial_stiffness / p.length * x * amplitude, rel=0.03)
    assert np.abs(bow + stern).max() < 0.01 * swing
    assert np.corrcoef(bow, stern)[0, 1] < -0.999


def test_layout_command_runs_every_tendon_and_writes_their_records(tmp_path, capsys):
    import csv

    from tlp_tether_sim.cli import main
    out = tmp_path / "run"
    assert main(["layout", "--duration", "2", "--nodes", "10", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "8 tendons" in text and "most loaded:" in text and "stern_1" in text
    rows = list(csv.reader(open(out / "summary.csv")))
    assert rows[0] == ["time", "most_loaded", "max_utilisation", "min_tension",
                       "least_tensioned"]
    assert len(rows) == 101 and rows[-1][1] in Layout.load(HYBRID).names
    bow = list(csv.reader(open(out / "tendon_bow_1.csv")))
    assert len(bow) == 101 and (out / "tendon_bow_1.json").is_file()
    # each tendon's design checks, fatigue included, and the governing ones printed
    import json
    checks = json.loads((out / "tendon_bow_1.json").read_text())["design_checks"]
    assert checks["utilisation"]["max"] == pytest.approx(
        max(float(r[8]) for r in bow[1:]), rel=1e-6)
    assert checks["fatigue"]["miner_damage"] > 0.0
    assert "governing: utilisation" in text and "fatigue at the most loaded section" in text
    # nothing is overwritten unless asked; a bad layout is refused with its reason
    assert main(["layout", "--duration", "2", "--nodes", "10", "--out", str(out)]) == 2
    assert "exists" in capsys.readouterr().err
    bad = write(tmp_path, "base: tether\ntendons: [{name: a, x: 0, y: 0, overrides: {x: 1}}]\n")
    assert main(["layout", str(bad), "--duration", "1"]) == 2
    assert "unknown override(s) x" in capsys.readouterr().err


def test_a_diverging_tendon_is_named_and_the_others_keep_their_steps():
    from tlp_tether_sim.model import SimulationError
    from tlp_tether_sim.model.layout import Tendon

    base = load_preset("tether", nodes=14, significant_wave_height=15.0)
    weak = base.replace(tension=0.05 * base.tension, initial_state="undeformed")  # buckles
    layout = Layout("three", "", base, (Tendon("a", 0.0, 0.0, base), Tendon("b", 10.0, 0.0, weak),
                                        Tendon("c", 20.0, 0.0, base)))
    tendons = TendonSet(layout)
    with pytest.raises(SimulationError, match="tendon b: .*buckling") as err:
        tendons.advance(3000)
    a, b, c = tendons.steppers
    assert (a.status, a.steps) == ("running", 3000)
    assert b.status == "failed" and 0 < b.steps == len(err.value.records) < 3000
    assert (c.status, c.steps) == ("running", 0)  # not started: the block stopped at b


@pytest.mark.parametrize("platform", ["prescribed", "coupled"])
def test_reset_restarts_on_the_same_sea_as_a_new_set_would(platform, monkeypatch):
    # the layout node's reset: no new sea, hull or RAO table, the same records as a new set
    from tlp_tether_sim.model import stepper as stepper_module

    layout = Layout.load("paper_tendon_mit_nrel_hull_layout.yaml", {"nodes": 12},
                         platform=platform)
    ts = TendonSet(layout)
    first = ts.advance(30)
    seas = [s.unit.sea for s in ts.steppers]
    built = []
    monkeypatch.setattr(stepper_module.WaveField, "from_parameters",
                        lambda *a, **k: built.append(a) or pytest.fail("a sea was built"))
    ts.reset()
    assert ts.time == 0.0 and all(s.steps == 0 for s in ts.steppers)
    assert all(s.unit.sea is sea for s, sea in zip(ts.steppers, seas)) and not built
    again = ts.advance(30)
    for name in layout.names:
        np.testing.assert_array_equal(again.tendons[name], first.tendons[name])
    np.testing.assert_array_equal(again.summary, first.summary)
    if platform == "coupled":
        np.testing.assert_array_equal(again.platform, first.platform)


def test_a_layouts_relative_files_are_read_from_its_own_folder(tmp_path, monkeypatch):
    from tlp_tether_sim.model.presets import config_dir
    folder = tmp_path / "site"
    folder.mkdir()
    text = (config_dir() / "tether.yaml").read_text()
    assert "    nodes: 120" in text
    (folder / "my_base.yaml").write_text(text.replace("    nodes: 120", "    nodes: 17"))
    layout_file = write(folder, "base: my_base.yaml\ntendons: [{name: a, x: 0, y: 0}]\n")
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)
    assert Layout.load(layout_file).base.nodes == 17
    # a name that is not beside the layout is still a shipped file
    assert Layout.load(write(folder, "base: tether.yaml\ntendons: [{name: a, x: 0, y: 0}]\n")
                       ).base.nodes == 120
