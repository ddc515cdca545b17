"""Study runner and sweeps: outputs from both starts read back as written, and the same
results on local processes and on Dask. (The ledger's own checks: test_ledger*.py.)"""

import csv

import numpy as np
import pytest

from tlp_tether_sim.studies import (REFINEMENT_DIVISORS, STARTS, STUDIES, run_study,
                                    summary_markdown)
from tlp_tether_sim.sweep import METRICS, aggregate, make_task, run_tasks


@pytest.fixture(scope="module")
def feedback(tmp_path_factory):
    """Study ``feedback`` (two cases) at 20 s per run, 2 seeds, from both starts, with its step
    refinement: the whole pipeline of a study at a small cost."""
    out = tmp_path_factory.mktemp("studies")
    return out, run_study("feedback", seeds=2, out=out, duration=20.0, workers=2)


def test_a_study_writes_its_runs_from_both_starts_and_reads_them_back(feedback):
    out, res = feedback
    folder = out / "feedback"
    study = STUDIES["feedback"]()
    rows = list(csv.DictReader((folder / "results.csv").open()))
    assert len(rows) == 2 * len(study.cases) * len(STARTS)
    assert {r["start"] for r in rows} == set(STARTS) and all(r["status"] == "ok" for r in rows)
    refined = list(csv.DictReader((folder / "refinement.csv").open()))
    assert len(refined) == len(study.cases) * len(STARTS) * len(REFINEMENT_DIVISORS)
    # what the summaries and the ledger read is what the runs gave, to the CSV's 9 digits
    r = res["results"]
    for run in res["runs"]:
        back = next(x for x in r.runs if x["case"] == run["label"] and x["seed"] == run["seed"]
                    and x["start"] == run["start"])
        for m in METRICS:
            assert back[m] == pytest.approx(float(f"{run[m]:.9g}"), rel=1e-12, nan_ok=True), m
    summary = list(csv.DictReader((folder / "summary.csv").open()))
    assert [(x["start"], x["case"]) for x in summary] == [(s, c.label) for s in STARTS
                                                          for c in study.cases]
    vals = [float(x["max_total_stress_pa"]) for x in rows
            if x["case"] == "feedback" and x["start"] == "undeformed"]
    got = next(x for x in summary if x["case"] == "feedback" and x["start"] == "undeformed")
    assert float(got["max_total_stress_mean_pa"]) == pytest.approx(np.mean(vals), rel=1e-8)
    # the paper's start takes the step of its axial mode, the feedback law's jumps likewise;
    # the constant tension from its equilibrium keeps the preset's
    steps = {(x["case"], x["start"]): x["time_step_s"] for x in rows}
    assert steps == {("constant", "static"): "0.02", ("constant", "undeformed"): "0.01",
                     ("feedback", "static"): "0.01", ("feedback", "undeformed"): "0.01"}


def test_a_studys_summary_holds_both_starts_its_trends_and_the_step_refinement(feedback):
    out, res = feedback
    folder = out / "feedback"
    md = (folder / "summary.md").read_text()
    assert md == summary_markdown(res["results"], ["metrics.png", "tip_histories.png",
                                                   "spectra.png"])
    for heading in ("## From the static start", "## From the paper's start",
                    "## The paper's trends", "## Step refinement",
                    "## The switching law and the step"):
        assert heading in md
    for name, trend in res["study"].trends.items():
        assert f"(`{name}`)" in md and trend.text in md
    for f in ("metrics.png", "tip_histories.png", "spectra.png"):
        assert (folder / f).stat().st_size > 5000


def test_seeds_differ_and_repeat():
    tasks = [make_task(preset="tether", duration=60.0, seed=s, label="x", changes={"nodes": 8})
             for s in (1, 2, 1)]
    r = run_tasks(tasks, workers=1)
    assert r[0]["max_abs_transverse_displacement"] == r[2]["max_abs_transverse_displacement"]
    assert r[0]["max_abs_transverse_displacement"] != r[1]["max_abs_transverse_displacement"]
    agg = aggregate(r, ["x"])
    assert agg["x"]["seeds"] == 3 and agg["x"]["max_total_stress"]["std"] > 0


def test_local_and_dask_executors_give_the_same_results():
    distributed = pytest.importorskip("dask.distributed")
    tasks = [make_task(preset="tether", duration=40.0, seed=s, label=f"Hs={h}",
                       changes={"significant_wave_height": h, "nodes": 10})
             for h in (9.0, 15.0) for s in (1, 2)]
    local = run_tasks(tasks, workers=2)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        remote = run_tasks(tasks, dask_address=cluster.scheduler_address)
    for a, b in zip(local, remote):
        assert a["label"] == b["label"] and a["seed"] == b["seed"]
        for key in ("max_abs_transverse_displacement", "max_total_stress",
                    "rms_axial_displacement"):
            assert a[key] == b[key]
    key = "max_abs_transverse_displacement"
    assert local[0][key] < local[2][key]


def test_sweep_command_with_a_yaml_file(tmp_path):
    import subprocess
    import sys

    spec = tmp_path / "sweep.yaml"
    spec.write_text("preset: tether\nparam: significant_wave_height\nvalues: [6.0, 12.0]\n"
                    "seeds: 2\nduration: 30\nset: {nodes: 8}\n")
    out = subprocess.run([sys.executable, "-m", "tlp_tether_sim", "sweep", "--file", str(spec),
                          "--out", str(tmp_path / "o"), "--workers", "2"], capture_output=True,
                         text=True, timeout=300, check=True).stdout
    rows = list(csv.DictReader((tmp_path / "o" / "sweep_results.csv").open()))
    assert len(rows) == 4 and {r["case"] for r in rows} == {"significant_wave_height=6",
                                                            "significant_wave_height=12"}
    assert "significant_wave_height=12" in out
    from cli_helpers import cli  # the refusal through the command's entry, in-process

    bad = cli("sweep", "--param", "nodes", "--values", "2,3", "--out", tmp_path / "b",
              timeout=120)
    assert bad.returncode == 2 and "nodes" in bad.stderr
