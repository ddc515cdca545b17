"""Issue 27, every case in files, the command line, bags and the offline model: each input is
refused in one line with the documented exit code (2 bad input, 3 a model that diverges or has
no static state), within bounded memory and before any work; names that key results are
unique; a full disk, a removed bag folder and a failed repair leave readable bags.

The command-line cases call the command's entry in this process (cli_helpers.cli) under an
address-space cap (CAP_BYTES above the process's size) and a generous time limit, so that an
input that would eat the machine fails here instead; one case runs the command as a user runs
it (a subprocess, under the same cap), and so do the nodes' cases.
"""

from __future__ import annotations

import os
import resource
import shutil
import subprocess
import sys
import tracemalloc
from pathlib import Path

import numpy as np
import pytest
import yaml
from cli_helpers import cli

from tlp_tether_sim.model import ParameterError, load_preset
from tlp_tether_sim.model.presets import config_dir

ROOT = Path(__file__).resolve().parents[1]
#: Address space of one command-line process (numba and LLVM reserve about 1 GB of it).
CAP_BYTES = 3 * 2**30
BOMB = ("  - &a0 [lol,lol,lol,lol,lol,lol,lol,lol,lol]\n"
        + "".join(f"  - &a{i} [" + ",".join([f"*a{i - 1}"] * 9) + "]\n" for i in range(1, 9)))


def _cap() -> None:
    resource.setrlimit(resource.RLIMIT_AS, (CAP_BYTES, CAP_BYTES))


def run(*args, timeout=240, env=None, cwd=ROOT):
    """The command line through its entry in this process, capped as :func:`run_process` is:
    (exit code, stdout, stderr)."""
    r = cli(*args, env=env, cwd=cwd, cap_bytes=CAP_BYTES, timeout=timeout)
    return r.returncode, r.stdout, r.stderr


def run_process(*args, timeout=240, env=None, cwd=ROOT):
    """The command line as a user runs it: (exit code, stdout, stderr)."""
    r = subprocess.run([sys.executable, "-m", "tlp_tether_sim", *map(str, args)],
                       capture_output=True, text=True, cwd=cwd, timeout=timeout,
                       preexec_fn=_cap, env={**os.environ, **(env or {})})
    return r.returncode, r.stdout, r.stderr


def refused(result, words, exit_code=2):
    """``result`` of :func:`run`: one ``error:`` line with ``words`` and the exit code, no
    traceback."""
    code, _, err = result
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert code == exit_code, err
    assert "Traceback" not in err, err
    assert len(lines) == 1 and lines[0].startswith("error: "), err
    assert words in lines[0], lines[0]


def layout_file(tmp_path, tendons, name="t", **keys) -> Path:
    doc = {"name": name, "base": "tlp_tendon", "platform": "coupled",
           "hull": "mit_nrel_tlp_hull.yaml", **keys, "tendons": tendons}
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


SPOKES = [{"name": f"t{i}", "x": x, "y": y}
          for i, (x, y) in enumerate([(27.0, 0.0), (-27.0, 0.0), (0.0, 27.0), (0.0, -27.0)])]
#: Pretension of each of SPOKES that balances the hull's excess buoyancy [N].
SPOKE_TENSION = 7.833e6


# ---- resource exhaustion ------------------------------------------------------------------
@pytest.mark.parametrize("where", ["source", "name", "override"])
def test_an_alias_bomb_in_a_layout_is_refused_in_one_line_in_bounded_memory(tmp_path, where):
    body = {"source": "source: *a8\n", "name": "name: *a8\n",
            "override": ""}[where]
    tendon = ("  - {name: bow_1, x: 27.0, y: 0.0, overrides: {tension: *a8}}\n"
              if where == "override" else "  - {name: bow_1, x: 27.0, y: 0.0}\n")
    path = tmp_path / "bomb.yaml"
    path.write_text("notes:\n" + BOMB + body + "base: tlp_tendon\nplatform: prescribed\n"
                    "tendons:\n" + tendon)
    assert path.stat().st_size < 1100
    refused(run("modes", "--layout", path, "--json"), "YAML nodes once its aliases")


@pytest.mark.parametrize("reader", ["scatter", "sweep", "rao", "hull", "current", "config",
                                    "set", "bag metadata"])
def test_an_alias_bomb_is_refused_by_every_reader_of_the_command_line(tmp_path, reader):
    path = tmp_path / "bomb.yaml"
    path.write_text("notes:\n" + BOMB + "source: *a8\n")
    args = {
        "scatter": ["assess", "fatigue", "--scatter", path, "--out", tmp_path / "o"],
        "sweep": ["sweep", "--file", path, "--out", tmp_path / "o"],
        "rao": ["simulate", "--duration", "0.1", "--out", tmp_path / "r.csv", "--set",
                "top_boundary=motion", "--set", "motion_source=rao", "--set",
                f"rao_file={path}"],
        "hull": ["platform-rao", path, "--x", "27", "--z", "-55", "--hs", "6", "--tp", "10",
                 "--out", tmp_path / "rao.yaml"],
        "current": ["modes", "--set", "current_profile=table", "--set",
                    f"current_table={path}"],
        "config": ["modes", "--config", path],
        "set": ["modes", "--set", "tension=" + "[" * 40 + "]" * 40],
        "bag metadata": ["plot", tmp_path / "bag"],
    }[reader]
    if reader == "bag metadata":
        (tmp_path / "bag").mkdir()
        shutil.copy(path, tmp_path / "bag" / "metadata.yaml")
        (tmp_path / "bag" / "bag.mcap").write_bytes(b"\x89MCAP0\r\n")
    code, _, err = run(*args)
    refused((code, "", err), "deeper than the limit" if reader == "set" else
            "YAML nodes once its aliases")


def test_a_params_file_bomb_is_refused_before_rclpy_init(tmp_path):
    path = tmp_path / "params.yaml"
    path.write_text("/**:\n  ros__parameters:\n    notes:\n"
                    + "".join("    " + ln + "\n" for ln in BOMB.splitlines()))
    r = subprocess.run([sys.executable, "-m", "tlp_tether_sim.nodes.simulator", "--ros-args",
                        "--params-file", str(path)], capture_output=True, text=True,
                       timeout=120, preexec_fn=_cap)
    assert r.returncode == 2 and "YAML nodes once its aliases" in r.stderr, r.stderr
    assert "Traceback" not in r.stderr


@pytest.mark.parametrize("node", ["layout_simulator", "recorder"])
def test_a_layout_bomb_given_to_a_node_is_refused_in_one_line(tmp_path, node):
    path = tmp_path / "bomb.yaml"  # main's nodes walked it to 0.7-1.0 GB, no answer in 60 s
    path.write_text("notes:\n" + BOMB + "source: *a8\nbase: tlp_tendon\nplatform: prescribed\n"
                    "tendons:\n  - {name: bow_1, x: 27.0, y: 0.0}\n")
    extra = ["-p", f"output:={tmp_path / 'bag'}"] if node == "recorder" else []
    r = subprocess.run([sys.executable, "-m", f"tlp_tether_sim.nodes.{node}", "--ros-args",
                        "-p", f"layout:={path}", *extra], capture_output=True, text=True,
                       timeout=120, preexec_fn=_cap)
    lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
    assert r.returncode == 2 and "Traceback" not in r.stderr, r.stderr
    assert len(lines) == 1 and "YAML nodes once its aliases" in lines[0], r.stderr
    assert not (tmp_path / "bag").exists()


def test_tendon_count_is_limited_and_the_duplicate_check_is_linear(tmp_path):
    from tlp_tether_sim.model.layout import MAX_TENDONS, Layout

    many = [{"name": f"t{i}", "x": 1.0, "y": 0.0} for i in range(1000)]
    with pytest.raises(ParameterError, match=f"1000 tendons, more than the limit of "
                                             f"{MAX_TENDONS}"):
        Layout.load(layout_file(tmp_path, many, platform="prescribed"))
    last = [{"name": f"t{i}", "x": 1.0, "y": 0.0} for i in range(MAX_TENDONS - 1)]
    with pytest.raises(ParameterError, match=f"tendon {MAX_TENDONS} .* duplicate name 't0'"):
        Layout.load(layout_file(tmp_path, last + [{"name": "t0", "x": 2.0, "y": 0.0}],
                                platform="prescribed"))


def test_memory_is_estimated_and_refused_before_the_allocation(monkeypatch):
    from tlp_tether_sim.model import Stepper
    from tlp_tether_sim.model.budget import BUDGET_VARIABLE, MemoryBudgetError, stepper_bytes

    monkeypatch.setenv(BUDGET_VARIABLE, "64M")
    p = load_preset("tether", nodes=5000, wave_components=10000, significant_wave_height=6.0)
    tracemalloc.start()
    estimate = round(stepper_bytes(p) / 2**20)
    with pytest.raises(MemoryBudgetError, match=rf"N = 5000 nodes x P = 10000 wave components "
                                                rf"needs about {estimate} MiB, more than the "
                                                r"memory budget of 64 MiB"):
        Stepper(p)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert peak < 2**20  # refused before anything was allocated
    # the estimate bounds what a stepper takes (measured peak: 40-44 bytes per node-component)
    small = load_preset("tether", nodes=200, wave_components=400, significant_wave_height=6.0)
    monkeypatch.delenv(BUDGET_VARIABLE)
    Stepper(load_preset("tether", nodes=8))  # the compiled code loaded outside the measure
    tracemalloc.start()
    Stepper(small)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert 0.5 * stepper_bytes(small) < peak < stepper_bytes(small)


def test_a_tendon_set_is_refused_with_its_estimate_before_any_stepper(tmp_path, monkeypatch):
    from tlp_tether_sim.model.budget import BUDGET_VARIABLE, MemoryBudgetError, stepper_bytes
    from tlp_tether_sim.model.layout import Layout
    from tlp_tether_sim.model.tendon_set import TendonSet

    monkeypatch.setenv(BUDGET_VARIABLE, "200M")
    layout = Layout.load(layout_file(tmp_path, SPOKES + [{**t, "name": t["name"] + "b"}
                                                         for t in SPOKES]),
                         {"wave_components": 10000}, platform="prescribed")
    estimate = round(8 * stepper_bytes(layout.base) / 2**20)
    with pytest.raises(MemoryBudgetError, match=r"the 8 tendons of layout 't' \(N = 120 nodes x "
                                                rf"P = 10000 wave components each\) needs about "
                                                rf"{estimate} MiB, more than the memory budget "
                                                r"of 200 MiB"):
        TendonSet(layout)


def test_a_layout_and_a_long_record_are_refused_with_their_estimate(tmp_path):
    env = {"TLP_TETHER_SIM_MEMORY_BUDGET": "200M"}
    code, _, err = run("layout", layout_file(tmp_path, SPOKES), "--platform", "prescribed",
                       "--duration", "1e6", "--nodes", "20", env=env)
    refused((code, "", err), "layout 't': 4 tendons over 50000000 steps needs about")
    code, _, err = run("sweep", "--param", "tension", "--values", "1.5e7", "--seeds", "1",
                       "--duration", "1e7", "--workers", "1", "--out", tmp_path / "o", env=env)
    refused((code, "", err), "1 run(s) at once of 1e+07 s each needs about")


def test_offline_memory_does_not_grow_with_the_run():
    # the command's own path: records streamed to the CSV, none kept (a 20x longer run takes
    # the same memory; main kept every row: 12.8 MB more here, and 642 MB at 10 h)
    import tempfile

    from tlp_tether_sim.cli import main

    peaks = []
    with tempfile.TemporaryDirectory() as tmp:
        # the first compiles; then 20000 and 100000 steps (main kept 12.8 MB more rows)
        for duration in (20.0, 400.0, 2000.0):
            tracemalloc.start()
            assert main(["simulate", "--duration", str(duration), "--nodes", "20", "--out",
                         f"{tmp}/r.csv", "--overwrite"]) == 0
            peaks.append(tracemalloc.get_traced_memory()[1])
            tracemalloc.stop()
    assert peaks[2] < peaks[1] + 1e6, [p / 1e6 for p in peaks]


# ---- names that key results ---------------------------------------------------------------
def test_two_sea_states_of_the_same_name_are_refused(tmp_path):
    from tlp_tether_sim.assess import read_scatter

    path = tmp_path / "s.yaml"
    path.write_text("duration: 60\nsea_states:\n"
                    "  - {name: calm, significant_wave_height: 1.0, probability: 0.9}\n"
                    "  - {name: calm, significant_wave_height: 6.0, probability: 0.1}\n")
    with pytest.raises(ParameterError, match="sea state 2: duplicate name 'calm'"):
        read_scatter(path)
    # unnamed states of the same Hs but another Tp get names of their own
    path.write_text("sea_states:\n"
                    "  - {significant_wave_height: 3.0, peak_period: 8.0, probability: 0.5}\n"
                    "  - {significant_wave_height: 3.0, peak_period: 9.0, probability: 0.5}\n")
    assert [s["name"] for s in read_scatter(path)["sea_states"]] == ["Hs 3 m, Tp 8 s",
                                                                     "Hs 3 m, Tp 9 s"]


def test_sweep_and_study_cases_of_the_same_name_are_refused(tmp_path):
    from tlp_tether_sim.studies import STUDIES
    from tlp_tether_sim.sweep import aggregate

    refused(run("sweep", "--param", "significant_wave_height", "--values", "9,9",
                 "--out", tmp_path / "o"), "duplicate sweep case 'significant_wave_height=9'")
    with pytest.raises(ParameterError, match="duplicate case 'a'"):
        aggregate([{"label": "a", "status": "ok"}], ["a", "a"])
    for name, study in STUDIES.items():  # every study's cases key its results
        labels = [c.label for c in study().cases]
        assert len(set(labels)) == len(labels), name


# ---- physical validity --------------------------------------------------------------------
def test_a_sea_beyond_its_breaking_limits_is_refused_everywhere(tmp_path):
    from tlp_tether_sim.model import Stepper
    from tlp_tether_sim.model.breaking import largest_wave_height

    with pytest.raises(ParameterError, match=r"above the depth-limited breaking height "
                                             r"0.78 x water_depth = 253.5 m"):
        load_preset("tether", significant_wave_height=1000.0)
    refused(run("modes", "--set", "significant_wave_height=1000"),
            "'significant_wave_height' = 1000 [m] is above the depth-limited breaking height")
    with pytest.raises(ParameterError, match=r"DNV-RP-C205 limit at this Tp is 1/15 "
                                             r"\(Hs <= 6.662 m\)"):
        load_preset("tether", spectrum="jonswap", peak_period=8.0, significant_wave_height=7.0)
    assert largest_wave_height(325.0, "jonswap", 15.0, 9.81) == pytest.approx(
        9.81 * 225 / (2 * np.pi * 25))
    # live: the node's parameter path is Stepper.update -> TetherParameters.replace
    s = Stepper(load_preset("tether", nodes=8))
    with pytest.raises(ParameterError, match="breaking height"):
        s.update(significant_wave_height=300.0)
    assert s.params.significant_wave_height == 15.0
    path = tmp_path / "s.yaml"
    path.write_text("sea_states:\n"
                    "  - {name: big, significant_wave_height: 1000, probability: 0.5}\n")
    refused(run("assess", "fatigue", "--scatter", path, "--out", tmp_path / "o"),
            "sea state 1 (big): parameter 'significant_wave_height' = 1000")
    assert not (tmp_path / "o" / "fatigue.json").exists()


def test_geometry_must_be_finite_and_a_missing_current_table_is_refused_at_load(tmp_path):
    hull = config_dir() / "mit_nrel_tlp_hull.yaml"
    code, _, err = run("platform-rao", hull, "--x", "nan", "--z", "-55", "--hs", "6", "--tp",
                       "10", "--out", tmp_path / "r.yaml")
    refused((code, _, err), "argument --x: nan is not a finite number")
    assert not (tmp_path / "r.yaml").exists()
    with pytest.raises(ParameterError, match=r"'current_table' = '/nonexistent/c.yaml': cannot "
                                             r"read it"):
        load_preset("tether", current_profile="table", current_table="/nonexistent/c.yaml")
    with pytest.raises(ParameterError, match="needs current_table"):
        load_preset("tether", current_profile="table")  # in still water too: a live current


@pytest.mark.parametrize("command", ["sweep", "study", "layout"])
def test_an_output_path_is_checked_before_the_runs(tmp_path, command):
    out = tmp_path / "taken"
    out.write_text("a file of mine")
    args = {"sweep": ["sweep", "--param", "tension", "--values", "1.5e7", "--seeds", "1",
                      "--duration", "1e5", "--workers", "1", "--out", out],
            "study": ["study", "lab_tension", "--seeds", "1", "--duration", "1e5",
                      "--workers", "1", "--out", out],
            "layout": ["layout", layout_file(tmp_path, SPOKES), "--duration", "1e4",
                       "--nodes", "20", "--out", out]}[command]
    # hours of runs before: this answers at once, before any (the timeout would catch main)
    refused(run(*args, timeout=200), f"--out {out} is a file; give a folder")
    assert out.read_text() == "a file of mine"


# ---- one line and the exit code, never a traceback ----------------------------------------
@pytest.mark.parametrize("text,words", [
    ("sea_states:\n  - {name: a, significant_wave_height: one, probability: 0.9}\n",
     "significant_wave_height [m] = 'one': expected a number"),
    ("sea_states:\n  - {name: a, significant_wave_height: 1, peak_period: ten, "
     "probability: 0.9}\n", "peak_period [s] = 'ten': expected a number"),
    ("seeds: 0\nsea_states:\n  - {name: a, significant_wave_height: 1, probability: 0.9}\n",
     "seeds = 0 is outside [1, 1000]"),
    ("seeds: many\nsea_states:\n  - {name: a, significant_wave_height: 1, probability: 0.9}\n",
     "seeds = 'many': expected a number"),
    ("seeds: 1.5\nsea_states:\n  - {name: a, significant_wave_height: 1, probability: 0.9}\n",
     "seeds = 1.5: expected a whole number"),
    ("stress_concentration_factor: lots\nsea_states:\n"
     "  - {name: a, significant_wave_height: 1, probability: 0.9}\n",
     "stress_concentration_factor = 'lots': expected a number"),
    ("sea_states:\n  - {name: a, significant_wave_height: 1, probability: .nan}\n",
     "probability = nan is outside (0, 1]"),
])
def test_scatter_files_with_words_for_numbers_or_bad_seeds_are_refused(tmp_path, text, words):
    from tlp_tether_sim.assess import read_scatter

    path = tmp_path / "s.yaml"
    path.write_text(text)
    with pytest.raises(ParameterError, match=words.replace("(", r"\(").replace(")", r"\)")
                       .replace("[", r"\[").replace("]", r"\]")):
        read_scatter(path)


@pytest.mark.parametrize("rows", ["[[0.1, 1.0, 0.0], [0.2, 1.0]]", "[[0.1, 1.0, 0], [0.2, 1, x]]",
                                  "[[0.1, 1.0, 0.0]]", "7", "[[0.1, 1.0, .nan], [0.2, 1, 0]]"])
def test_ragged_or_wordy_rao_tables_are_refused(tmp_path, rows):
    from tlp_tether_sim.model.motion import RaoTable

    path = tmp_path / "rao.yaml"
    path.write_text(f"surge: {rows}\n")
    with pytest.raises(ParameterError, match="'surge' must be rows of"):
        RaoTable.load(path)


@pytest.mark.parametrize("text,words", [
    ("- 1\n- 2\n", "expected a mapping with 'param' and 'values', found list"),
    ("param: significant_wave_height\nvalues: 9\n", "'values' must be a non-empty list"),
    ("param: significant_wave_height\nvalues: [9]\nseeds: x\n", "seeds = 'x': expected a number"),
    ("param: significant_wave_height\nvalues: [9]\nset: [1, 2]\n", "'set' must be a mapping"),
    ("param: [1]\nvalues: [9]\n", "'param' must be a name"),
    ("param: significant_wave_height\nvalues: [9]\nduration: -5\n",
     "duration [s] = -5 is outside (0, 2.592e+06]"),
    ("param: significant_wave_height\nvalues: [9]\ntypo: 1\n", "unknown key(s) typo"),
    ("param: significant_wave_height\nvalues: [.nan]\n", "is not a finite number"),
    ("param: significant_wave_height\nvalues: '0:1:100000000'\n", "count 100000000 is outside"),
])
def test_bad_sweep_files_are_one_line_and_exit_2(tmp_path, text, words):
    path = tmp_path / "sweep.yaml"
    path.write_text(text)
    refused(run("sweep", "--file", path, "--out", tmp_path / "o"), words)


def _bag_of(path: Path, topics: list[str]) -> Path:
    """A bag with 20 tip displacements on each of ``topics``."""
    from rosbags.typesys import Stores, get_typestore

    from tlp_tether_sim.bag import BagWriter

    store = get_typestore(Stores.ROS2_JAZZY)
    kind = "geometry_msgs/msg/Vector3Stamped"
    w = BagWriter(path)
    for t in topics:
        w.add_topic(t, kind)
    for k in range(20):
        for t in topics:
            msg = store.types[kind](header=store.types["std_msgs/msg/Header"](
                stamp=store.types["builtin_interfaces/msg/Time"](sec=k, nanosec=0),
                frame_id="tether_anchor"), vector=store.types["geometry_msgs/msg/Vector3"](
                x=0.01 * k, y=0.0, z=0.001 * k))
            w.write(t, (k + 1) * 10**9, bytes(store.serialize_cdr(msg, kind)))
    w.close()
    return path


@pytest.mark.parametrize("case,words", [
    ("empty.csv", "expected a header 'time_s,...'"),
    ("header.csv", "0 rows; expected at least two"),
    ("words.csv", "could not convert string"),
    ("random.mcap", "random.mcap is not an MCAP file"),
    ("garbage.db3", "file is not a database"),
    ("/dev/zero", "not a regular file"),
    ("layout_bag", "holds 2 simulators' topics (/tendon_a/, /tendon_b/); choose one with "
                   "--namespace"),
])
def test_plot_refuses_what_it_cannot_read_in_one_line(tmp_path, case, words):
    from tlp_tether_sim.model.stepper import CSV_COLUMNS

    path = tmp_path / case
    if case == "empty.csv":
        path.write_text("")
    elif case == "header.csv":
        path.write_text(",".join(CSV_COLUMNS) + "\n")
    elif case == "words.csv":
        path.write_text(",".join(CSV_COLUMNS) + "\n" + ",".join(["one"] * len(CSV_COLUMNS))
                        + "\n")
    elif case in ("random.mcap", "garbage.db3"):
        path.write_bytes(np.random.default_rng(27).bytes(5000))
    elif case == "/dev/zero":
        path = Path(case)
    else:
        _bag_of(path, ["/tendon_a/tip_displacement", "/tendon_b/tip_displacement"])
    refused(run("plot", path, "--out", tmp_path / "figures"), words)
    if case == "layout_bag":  # one of them can be plotted
        code, out, err = run("plot", path, "--namespace", "/tendon_b", "--out",
                             tmp_path / "figures")
        assert code == 0 and "tip_transverse_displacement" in out, err


def test_a_recorder_flush_period_out_of_range_is_one_line_and_exit_2(tmp_path):
    r = subprocess.run([sys.executable, "-m", "tlp_tether_sim.nodes.recorder", "--ros-args",
                        "-p", f"output:={tmp_path / 'bag'}", "-p", "flush_period:=0.0"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "Traceback" not in r.stderr, r.stderr
    assert "flush_period out of range Min: 0.05, Max: 1.0" in r.stderr
    assert not (tmp_path / "bag").exists()


@pytest.mark.parametrize("case,words", [
    ("sound", None),
    ("one tendon", "the 1 tendons' pretension carries 25 % of the hull's excess buoyancy"),
    ("500 m out", "tendon t0 at (500, 0) m is 473 m outside the hull's fairleads"),
    # one 200 m tendon (its connector 60 m deeper) is a sound platform with a coupled
    # sway-roll-yaw mode, not a failure (test_coupled_platform: its modes by energy)
    ("overridden length", None),
])
def test_layouts_whose_statics_fail_exit_3_naming_the_tendon(tmp_path, case, words):
    tendons = {"sound": SPOKES, "one tendon": SPOKES[:1],
               "500 m out": [{**SPOKES[0], "x": 500.0}] + SPOKES[1:],
               "overridden length": [{**SPOKES[0], "overrides": {"length": 200.0}}] + SPOKES[1:]
               }[case]
    # at this pretension the four spokes hold the hull (31.33 MN of excess buoyancy): each
    # case fails by its own defect
    code, _, err = run("layout", layout_file(tmp_path, tendons), "--duration", "1", "--nodes",
                       "20", "--set", f"tension={SPOKE_TENSION}")
    if words is None:
        assert code == 0, err
        return
    # the platform's modes (solved first since it moves in six degrees of freedom) or its
    # static state, whichever fails first, with the same likely input
    refused((code, "", err), "likely input: ", exit_code=3)
    assert ("the coupled platform found no static equilibrium" in err
            or "period of layout 't' found no fixed point" in err), err
    assert words in err


def test_modes_of_a_tendon_that_buckles_under_its_weight_exit_3():
    refused(run("modes", "--set", "density=30000", "--set", "tension=0"),
            "the tendon has no stable static state", exit_code=3)


def test_a_storm_that_diverges_exits_3_naming_the_cause_and_the_likely_input(tmp_path):
    code, _, err = run("assess", "storm", "--seeds", "3", "--duration", "10", "--workers", "1",
                       "--set", "nodes=20", "--set", "divergence_strain_factor=1.0",
                       "--set", "tension=3.26e7", "--set", "significant_wave_height=20",
                       "--out", tmp_path / "o")
    refused((code, "", err), "3 of 3 storms diverged; seed 1: diverged: the fibre strain exceeded "
                       "divergence_strain_factor", exit_code=3)
    assert "likely input: tension = 3.26e+07 N (T/A = 356.6 MPa" in err


def test_an_internal_error_is_one_line_and_exit_1(monkeypatch, capsys):
    from tlp_tether_sim import cli

    def broken(args):
        raise KeyError("boom")

    monkeypatch.setattr(cli, "cmd_modes", broken)  # a bug anywhere in a command
    assert cli.main(["modes"]) == cli.EXIT_INTERNAL
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "internal error (KeyError: 'boom')" in err


# ---- bags ---------------------------------------------------------------------------------
FLOAT = "std_msgs/msg/Float64"


def _fill_small(writer, topics=8, flush_every=50) -> int:
    """Small messages on several topics until writing fails; the count written."""
    from rosbags.typesys import Stores, get_typestore

    store = get_typestore(Stores.ROS2_JAZZY)
    for t in range(topics):
        writer.add_topic(f"/topic_{t}", FLOAT)
    data = bytes(store.serialize_cdr(store.types[FLOAT](data=1.0), FLOAT))
    k = 0
    while writer.write(f"/topic_{k % topics}", k + 1, data):
        k += 1
        if k % flush_every == 0:
            writer.flush()
        assert k < 10**6
    return k


@pytest.mark.parametrize("storage", ["mcap", "sqlite3"])
def test_after_a_full_disk_the_bag_is_readable_as_it_is(tmp_path, storage):
    from rosbags.rosbag2 import Reader

    from tlp_tether_sim.bag import BagWriter
    from test_bag import _tmpfs

    with _tmpfs(tmp_path / "small", "size=256k") as mnt:
        writer = BagWriter(mnt / "run", storage=storage, flush_period=1e9)
        written = _fill_small(writer)
        assert writer.error is not None and ("No space left" in writer.error
                                             or "disk is full" in writer.error)
        writer.close()
        assert "bag-repair" not in writer.error  # nothing left to do
        with Reader(mnt / "run") as reader:  # no repair, no space freed
            assert reader.message_count == writer.safe > 0.9 * written - 50
        assert not (mnt / "run" / ".tlp_tether_sim_reserve").exists()


def test_bag_repair_keeps_your_metadata_yaml_and_marks_nothing_as_its_own(tmp_path):
    from rosbags.rosbag2 import Reader

    from tlp_tether_sim.bag import MARKER, BagWriter, is_our_bag, repair_bag

    bag = tmp_path / "run"
    w = BagWriter(bag, flush_period=1e9)
    w.add_topic("/t", FLOAT)
    for k in range(30):
        w.write("/t", k + 1, b"\x00\x01\x00\x00" + np.float64(k).tobytes())
        if k % 10 == 9:
            w.flush()
    w._writer.storage.bio.close()  # a crash: no summary, no metadata.yaml
    w._writer = None
    (bag / MARKER).unlink()  # somebody else's bag folder
    mine = "my own notes about this run\n"
    (bag / "metadata.yaml").write_text(mine)
    res = repair_bag(bag)
    assert res["repaired"] and res["messages"] == 30
    assert (bag / "metadata.yaml.damaged").read_text() == mine  # kept, not overwritten
    with Reader(bag) as reader:
        assert reader.message_count == 30
    assert not (bag / MARKER).exists() and not is_our_bag(bag)  # still not ours to delete


def test_a_failed_repair_leaves_nothing_and_the_next_one_works(tmp_path, monkeypatch):
    from rosbags.rosbag2 import Writer

    from tlp_tether_sim.bag import BagError, BagWriter, repair_bag

    bag = tmp_path / "run"
    w = BagWriter(bag, flush_period=1e9)
    w.add_topic("/t", FLOAT)
    for k in range(20):
        w.write("/t", k + 1, b"\x00\x01\x00\x00" + np.float64(k).tobytes())
    w.flush()
    w._writer.storage.bio.close()
    w._writer = None
    before = sorted(p.name for p in bag.iterdir())
    real = Writer.write

    def full(self, *a, **k):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(Writer, "write", full)
    with pytest.raises(BagError, match="No space left on device; nothing was changed"):
        repair_bag(bag)
    assert not (tmp_path / ".run.repairing").exists()
    assert sorted(p.name for p in bag.iterdir()) == before
    monkeypatch.setattr(Writer, "write", real)
    assert repair_bag(bag)["messages"] == 20


@pytest.mark.parametrize("storage", ["mcap", "sqlite3"])
def test_removing_the_bag_folder_while_recording_stops_it_in_one_line(tmp_path, storage):
    from tlp_tether_sim.bag import BagWriter

    bag = tmp_path / "run"
    w = BagWriter(bag, storage=storage, flush_period=1e9)
    w.add_topic("/t", FLOAT)
    for k in range(10):
        assert w.write("/t", k + 1, b"\x00\x01\x00\x00" + np.float64(k).tobytes())
    w.flush()
    shutil.rmtree(bag)
    w.write("/t", 11, b"\x00\x01\x00\x00" + np.float64(11).tobytes())
    w.flush()  # the next flush finds it gone
    assert w.error.startswith(f"the bag folder {bag} was removed while recording; the ")
    assert w.error.endswith(" messages written went with it")
    assert not w.write("/t", 12, b"\x00\x01\x00\x00" + np.float64(12).tobytes())
    w.close()  # no exception, nothing recreated
    assert not bag.exists()


def test_the_recorder_reports_a_removed_folder_in_one_line(tmp_path):
    import signal
    import time

    import rclpy
    from std_msgs.msg import Float64

    from ros_helpers import ros_context, spin_until

    bag = tmp_path / "run"
    with ros_context() as (ctx, ex):
        node = rclpy.node.Node("remover", context=ctx)
        ex.add_node(node)
        pub = node.create_publisher(Float64, "/rm_test/tension", 100)
        proc = subprocess.Popen([sys.executable, "-m", "tlp_tether_sim.nodes.recorder",
                                 "--ros-args", "-r", "__ns:=/rm_test", "-p", f"output:={bag}",
                                 "-p", "topics:=['tension']"], stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True)
        try:
            assert spin_until(ex, lambda: pub.get_subscription_count() > 0, 60)
            for k in range(50):
                pub.publish(Float64(data=float(k)))
                spin_until(ex, lambda: False, 0.01)
            shutil.rmtree(bag)
            deadline = time.monotonic() + 30
            while time.monotonic() < deadline:  # flushed every 0.5 s: the next one sees it
                pub.publish(Float64(data=1.0))
                spin_until(ex, lambda: False, 0.05)
                if proc.poll() is not None:
                    break
            proc.send_signal(signal.SIGINT)
            _, err = proc.communicate(timeout=30)
        finally:
            if proc.poll() is None:
                proc.kill()
    assert proc.returncode == 0 and "Traceback" not in err, err
    assert f"recording stopped: the bag folder {bag} was removed while recording" in err
    assert not bag.exists()


def test_exit_codes_are_documented():
    from tlp_tether_sim import cli

    text = (ROOT / "README.md").read_text()
    for code in (cli.EXIT_OK, cli.EXIT_INTERNAL, cli.EXIT_BAD_INPUT, cli.EXIT_DIVERGED):
        assert f"| {code} |" in text, code
    assert "TLP_TETHER_SIM_MEMORY_BUDGET" in text and cli.TRACEBACK_VARIABLE in text


@pytest.mark.parametrize("args,words", [
    (["platform-rao", "mit_nrel_tlp_hull.yaml", "--x", "nan", "--hs", "2", "--tp", "8",
      "--out", "x.csv"], "argument --x: nan is not a finite number"),
    (["layout", "--duration", "-1"], "argument --duration: -1 is outside (0, inf)"),
    (["modes", "--no-such-option"], "unrecognized arguments: --no-such-option"),
])
def test_a_bad_option_is_one_line_not_the_usage_block(args, words):
    refused(run(*args, timeout=60), words)


def test_the_command_as_a_process_refuses_in_one_line_under_the_cap(tmp_path):
    # the cases above through the entry in this process; here as a user's process: argparse's
    # exit through the interpreter, and a bomb read under the process's own address-space cap
    refused(run_process("modes", "--no-such-option", timeout=60),
            "unrecognized arguments: --no-such-option")
    path = tmp_path / "bomb.yaml"
    path.write_text("notes:\n" + BOMB + "source: *a8\n")
    refused(run_process("modes", "--config", path), "YAML nodes once its aliases")
    # the two commands whose other cases all run in-process: one refusal each as a process
    refused(run_process("platform-rao", config_dir() / "mit_nrel_tlp_hull.yaml", "--x", "nan",
                        "--z", "-55", "--hs", "6", "--tp", "10", "--out", tmp_path / "r.yaml"),
            "argument --x: nan is not a finite number")
    refused(run_process("study", "lab_tension", "--seeds", "1", "--duration", "1e5",
                        "--workers", "1", "--out", path, timeout=200),
            f"--out {path} is a file; give a folder")
