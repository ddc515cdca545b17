"""The command line, as other programs use it (subprocess, JSON, CSV).

A test about what a command writes or refuses calls the command's entry in this process
(:func:`call`, cli_helpers.cli: 1-3.5 CPU s less per case); the process itself, as a user
starts it, is checked by test_modes_json, test_simulate_writes_csv_with_header and
test_modes_runs_as_plain_python_without_importing_numba.
"""

import csv
import json
import math
import subprocess
import sys
from pathlib import Path

import pytest
from cli_helpers import cli

ROOT = Path(__file__).resolve().parents[1]
CONFIG = ROOT / "config" / "tether.yaml"


def run(*args, check=True):
    return subprocess.run([sys.executable, "-m", "tlp_tether_sim", *args], capture_output=True,
                          text=True, check=check, cwd=ROOT, timeout=300)


def call(*args, check=True):
    """:func:`run` through the command's entry in this process."""
    r = cli(*args, cwd=ROOT, timeout=300)
    if check and r.returncode:
        raise subprocess.CalledProcessError(r.returncode, r.args, r.stdout, r.stderr)
    return r


def test_modes_json():
    out = json.loads(run("modes", "--config", str(CONFIG), "--json").stdout)
    assert set(out) >= {"static_tip_axial_displacement_m", "transverse_frequencies_hz",
                        "axial_frequencies_hz", "nodes", "parameters"}
    assert out["nodes"] == 120
    t, a = out["transverse_frequencies_hz"], out["axial_frequencies_hz"]
    assert t == sorted(t) and a == sorted(a) and len(t) >= 3
    p = out["parameters"]
    # the static stretch reported is T L / EA + p L^2 / 2 EA of the parameters reported
    ea = p["youngs_modulus"] * math.pi / 4 * (p["outer_diameter"] ** 2 - p["inner_diameter"] ** 2)
    m = p["density"] * ea / p["youngs_modulus"]
    pw = (p["fluid_density"] * math.pi / 4 * p["buoyancy_diameter"] ** 2 - m) * p["gravity"]
    expected = (p["tension"] * p["length"] + pw * p["length"] ** 2 / 2) / ea
    assert out["static_tip_axial_displacement_m"] == pytest.approx(expected, rel=1e-9)


def test_modes_set_and_nodes_shorthand():
    a = json.loads(call("modes", "--config", str(CONFIG), "--json", "--nodes", "28",
                       "--set", "tension=2.0e7", "--set", "base_spring_stiffness=.inf").stdout)
    assert a["nodes"] == 28
    assert a["parameters"]["tension"] == 2.0e7
    assert a["parameters"]["base_spring_stiffness"] == "inf"


def test_bad_parameter_is_a_clear_error():
    r = call("modes", "--config", str(CONFIG), "--set", "nodes=3", check=False)
    assert r.returncode == 2
    assert "nodes" in r.stderr and "3" in r.stderr and "[4, 5000]" in r.stderr
    r = call("modes", "--config", str(CONFIG), "--set", "typo_name=1", check=False)
    assert r.returncode == 2 and "typo_name" in r.stderr


def test_simulate_writes_csv_with_header(tmp_path):
    out = tmp_path / "run.csv"
    r = run("simulate", "--config", str(CONFIG), "--duration", "20", "--out", str(out),
            "--set", "significant_wave_height=12")
    assert "max total stress" in r.stdout
    rows = list(csv.DictReader(out.open()))
    assert len(rows) == 1000
    assert list(rows[0]) == ["time_s", "tip_axial_displacement_m", "tip_transverse_displacement_m",
                             "max_axial_stress_pa", "max_bending_stress_pa", "max_total_stress_pa",
                             "tension_n", "wave_elevation_m", "utilisation",
                             "min_effective_tension_n", "max_effective_tension_n",
                             "base_rotation_rad", "top_rotation_rad", "base_moment_nm",
                             "top_force_x_n", "top_force_z_n", "utilisation_von_mises",
                             "utilisation_axial_bending", "min_wall_tension_n",
                             "max_wall_tension_n", "tip_out_of_plane_displacement_m",
                             "top_force_y_n", "base_rotation_out_of_plane_rad",
                             "top_rotation_out_of_plane_rad", "base_moment_out_of_plane_nm"]
    assert float(rows[-1]["time_s"]) == pytest.approx(20.0)
    assert float(rows[0]["tension_n"]) == pytest.approx(1562.5 * 9810)
    meta = json.loads(out.with_suffix(".json").read_text())
    assert meta["parameters"]["significant_wave_height"] == 12.0


def test_simulate_harmonic_law_and_fatigue_at_the_most_loaded_section(tmp_path):
    out = tmp_path / "h.csv"
    r = call("simulate", "--duration", "60", "--out", str(out), "--mode", "harmonic",
            "--amplitude", "3.0e6", "--frequency", "6.0", "--set", "significant_wave_height=0")
    rows = list(csv.DictReader(out.open()))
    t = [float(x["time_s"]) for x in rows]
    tension = [float(x["tension_n"]) for x in rows]
    t0 = 1562.5 * 9810
    # the law is applied over the step that ends at t: T0 - S cos(w (t - dt))
    assert tension[10] == pytest.approx(t0 - 3.0e6 * math.cos(6.0 * (t[10] - 0.02)), rel=1e-8)
    meta = json.loads(out.with_suffix(".json").read_text())
    f = meta["design_checks"]["fatigue"]
    assert meta["tension_law"] == "harmonic" and "DNV-RP-C203" in f["curve"]
    # the same damage from an independent run of the model at the section reported
    import numpy as np

    from tlp_tether_sim.analysis.fatigue import miner_damage
    from tlp_tether_sim.control import HarmonicTension
    from tlp_tether_sim.model import Stepper, load_preset

    p = load_preset("tether", significant_wave_height=0.0)
    law = HarmonicTension(p.tension, 3.0e6, 6.0)
    steps = 3000
    hist = np.zeros((steps, p.nodes + 1))
    s = Stepper(p)
    s.reset(tension=law.tension(0.0))  # as simulate starts: from the equilibrium at T(0)
    rec = s.advance(np.array([law.tension(k * p.time_step) for k in range(steps)]),
                    stress_history=hist)
    k = int(round(f["section_x_m"] / (p.length / p.nodes)))
    mine = miner_damage(hist[:, k], rec.time[-1] - rec.time[0], thickness=0.03)
    assert f["miner_damage"] == pytest.approx(mine.damage, rel=1e-9)
    assert f["section_x_m"] == pytest.approx(k * p.length / p.nodes)
    assert "most loaded section" in r.stdout and "utilisation" in r.stdout


@pytest.mark.parametrize("argv,words", [
    (["simulate", "--duration", "-5"], "argument --duration: -5 is outside (0, inf)"),
    (["simulate", "--duration", "0"], "argument --duration: 0 is outside (0, inf)"),
    (["simulate", "--duration", "inf"], "argument --duration: inf is not a finite number"),
    (["simulate", "--duration", "1", "--every", "0"], "argument --every: 0 is outside [1, inf)"),
    (["simulate", "--duration", "1", "--every", "-1"], "argument --every: -1 is outside [1, inf)"),
    (["simulate", "--duration", "1", "--set", "tension=.inf"],
     "'tension' = inf [N] must be finite"),
    (["simulate", "--duration", "1", "--set", "significant_wave_height=.inf"],
     "'significant_wave_height' = inf [m] must be finite"),
    (["modes", "--set", "tension=-1e9"],
     "'tension' = '-1e9' [N] is outside the allowed range [0, inf)"),
    (["modes", "--count", "0"], "argument --count: 0 is outside [1, inf)"),
])
def test_bad_input_exits_2_with_name_value_and_range(tmp_path, argv, words):
    if argv[0] == "simulate":
        argv = argv + ["--out", str(tmp_path / "run.csv")]
    r = call(*argv, check=False)
    assert r.returncode == 2, r.stderr
    assert words in r.stderr and "Traceback" not in r.stderr
    assert not (tmp_path / "run.csv").exists()


def test_output_and_config_files_are_checked(tmp_path):
    r = call("simulate", "--duration", "1", "--out", str(tmp_path), check=False)
    assert r.returncode == 2 and "is a directory" in r.stderr
    out = tmp_path / "run.csv"
    out.write_text("precious")
    r = call("simulate", "--duration", "1", "--out", str(out), check=False)
    assert r.returncode == 2 and "--overwrite" in r.stderr
    assert out.read_text() == "precious"  # not overwritten silently
    r = call("simulate", "--duration", "0.1", "--out", str(out), "--overwrite", check=False)
    assert r.returncode == 0 and out.read_text().startswith("time_s")
    bad = tmp_path / "bad.yaml"
    bad.write_text("a: [unclosed\n")
    r = call("modes", "--config", str(bad), check=False)
    assert r.returncode == 2 and "not valid YAML" in r.stderr and "Traceback" not in r.stderr
    r = call("modes", "--config", str(tmp_path / "missing.yaml"), check=False)
    assert r.returncode == 2 and "No such file" in r.stderr
    bad.write_text("- a list\n")
    r = call("modes", "--config", str(bad), check=False)
    assert r.returncode == 2 and "ros__parameters" in r.stderr and "Traceback" not in r.stderr


def test_every_output_says_version_seed_and_parameters(tmp_path):
    from tlp_tether_sim import __version__

    out = tmp_path / "run.csv"
    call("simulate", "--duration", "2", "--out", str(out), "--set", "wave_seed=7")
    sweep = tmp_path / "sweep"
    call("sweep", "--param", "significant_wave_height", "--values", "4,8", "--seeds", "2",
        "--duration", "5", "--out", str(sweep))
    docs = {"run.json": json.loads(out.with_suffix(".json").read_text()),
            "modes": json.loads(call("modes", "--json", "--set", "wave_seed=7").stdout),
            "sweep_results.json": json.loads((sweep / "sweep_results.json").read_text()),
            "sweep_summary.json": json.loads((sweep / "sweep_summary.json").read_text())}
    for name, doc in docs.items():
        assert doc["tlp_tether_sim"] == __version__, name
        assert doc["parameters"]["length"] == 260.0, name
    assert docs["run.json"]["seed"] == docs["modes"]["seed"] == 7
    for name in ("sweep_results.json", "sweep_summary.json"):  # over seeds: listed, not one
        assert "seed" not in docs[name] and docs[name]["sweep"]["seeds"] == 2


def test_streamed_csv_keeps_every_nth_row_across_blocks_and_the_failing_block(tmp_path):
    import csv as csvlib

    from tlp_tether_sim.model import Stepper, load_preset
    from tlp_tether_sim.writers import RecordsWriter

    p = load_preset("tether", nodes=10)
    rec = Stepper(p).advance(p.tension, steps=1000)
    path = tmp_path / "s.csv"
    writer = RecordsWriter(path, every=7)
    for k in range(0, 1000, 333):  # blocks that do not divide by 7
        writer.write(rec[k:k + 333])
    writer.finish(p, {"note": "x"})
    rows = list(csvlib.reader(path.open()))
    assert len(rows) - 1 == len(rec[::7]) == writer.rows_out
    assert [float(v) for v in rows[1 + 5]] == pytest.approx(list(rec[35]), rel=1e-8)
    assert json.loads(path.with_suffix(".json").read_text())["note"] == "x"


def test_the_compiled_csv_formatter_writes_what_percent_9g_writes():
    import numpy as np

    from tlp_tether_sim.writers import format_rows

    rng = np.random.default_rng(7)
    values = np.concatenate([
        rng.standard_normal(50000) * 10.0 ** rng.integers(-15, 15, 50000),
        rng.integers(-10**9, 10**9, 5000).astype(float), rng.integers(0, 4000, 4000) * 0.25,
        [0.0, -0.0, math.nan, math.inf, -math.inf, 5e-324, 2.5e-310, 1.7e308, 1e-5, 1e-4,
         123456789.5, 123456788.5, 999999999.5, 9.9999999995, 1e9, 1e16, 100.0]])
    rows = values[: len(values) // 4 * 4].reshape(-1, 4)
    expected = "".join(",".join("%.9g" % x for x in row) + "\n" for row in rows)
    assert format_rows(rows).decode("ascii") == expected


def _imported(*args: str) -> set[str]:
    """The modules a ``python -X importtime`` run of ``args`` imported (it must exit 0)."""
    r = subprocess.run([sys.executable, "-X", "importtime", *args], capture_output=True,
                       text=True, cwd=ROOT, timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    return {line.rsplit("|", 1)[-1].strip() for line in r.stderr.splitlines()
            if line.startswith("import time:")}


def _heavy(imported: set[str]) -> set[str]:
    return {m for m in imported if m.split(".")[0] in ("numba", "scipy")}


def test_parsing_the_command_line_imports_no_numba_and_no_scipy():
    # the arguments are parsed before the model is imported: --help and the commands
    # without the model start in a fraction of a second
    assert not _heavy(_imported("-m", "tlp_tether_sim", "--help"))
    assert not _heavy(_imported("-m", "tlp_tether_sim", "plot", "--help"))
    # a command's own options, built from the model's tables, are there for that command
    r = run("simulate", "--help")
    from tlp_tether_sim.control.laws import LAW_PARAMETERS

    for lp in LAW_PARAMETERS:
        assert f"--{lp.name.replace('_', '-')}" in r.stdout
    from tlp_tether_sim.studies import STUDIES

    r = run("study", "no_such_study", check=False)
    assert r.returncode == 2 and "invalid choice: 'no_such_study'" in r.stderr
    assert all(name in r.stderr for name in STUDIES)


def test_the_controller_node_imports_no_numba_and_no_scipy():
    pytest.importorskip("rclpy")
    assert not _heavy(_imported("-c", "import tlp_tether_sim.nodes.controller"))


def test_modes_runs_as_plain_python_without_importing_numba():
    # modes starts in ~1 s: the compiled beam functions run as Python there (loading numba's
    # cache alone took 0.7 s); the result is the compiled one
    from tlp_tether_sim.cli import modes_report
    from tlp_tether_sim.model import load_preset

    r = subprocess.run([sys.executable, "-X", "importtime", "-m", "tlp_tether_sim", "modes",
                        "--preset", "tlp_tendon", "--json"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr[-2000:]
    imported = {line.rsplit("|", 1)[-1].strip() for line in r.stderr.splitlines()
                if line.startswith("import time:")}
    assert "tlp_tether_sim.model.kernels" in imported
    assert not {m for m in imported if m == "numba" or m.startswith("numba.")}
    report = json.loads(r.stdout)
    compiled = modes_report(load_preset("tlp_tendon"))
    for key in ("static_tip_axial_displacement_m", "static_tip_transverse_displacement_m",
                "transverse_frequencies_hz", "axial_frequencies_hz"):
        assert report[key] == pytest.approx(compiled[key], rel=1e-12, abs=1e-15)
