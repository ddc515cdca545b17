"""Study runner and sweeps: outputs, and the same results on local processes and on Dask."""

import csv

import numpy as np
import pytest

from tlp_tether_sim.ledger import (NOT_REPRODUCED, NOT_REPRODUCIBLE, REPRODUCED, VERDICTS,
                                   counts)
from tlp_tether_sim.studies import STUDIES, run_all
from tlp_tether_sim.sweep import aggregate, make_task, run_tasks


#: Every claim of the paper the ledger must hold, in its order (kept here, not read from the
#: code: a claim dropped from the ledger fails this list).
CLAIMS = """
pm_peak fourteen_nodes table3_0B_max_total_stress table3_0B_max_abs_axial_displacement
table3_0B_max_abs_transverse_displacement table3_5B_max_total_stress
table3_5B_max_abs_axial_displacement table3_5B_max_abs_transverse_displacement
table3_10B_max_total_stress table3_10B_max_abs_axial_displacement
table3_10B_max_abs_transverse_displacement table3_15B_max_total_stress
table3_15B_max_abs_axial_displacement table3_15B_max_abs_transverse_displacement
table3_20B_max_total_stress table3_20B_max_abs_axial_displacement
table3_20B_max_abs_transverse_displacement table3_25B_max_total_stress
table3_25B_max_abs_axial_displacement table3_25B_max_abs_transverse_displacement
table3_30B_max_total_stress table3_30B_max_abs_axial_displacement
table3_30B_max_abs_transverse_displacement table3_35B_max_total_stress
table3_35B_max_abs_axial_displacement table3_35B_max_abs_transverse_displacement
table3_50B_max_total_stress table3_50B_max_abs_axial_displacement
table3_50B_max_abs_transverse_displacement table3_100B_max_total_stress
table3_100B_max_abs_axial_displacement table3_100B_max_abs_transverse_displacement
lab_both_decrease lab_transverse_decrease lab_stress_minimum lab_stress_falls_rises
lab_geometric_then_elongation lab_axial_frequency lab_high_frequency pretension_share
section_ea section_ei section_mass hs_transverse hs_stress table6_Hs=9m table6_Hs=12m
table6_Hs=15m table6_Hs=20m hs_below_yield hs_axial_constant hs_axial_from_tension
psd_axial_395 psd_transverse_0366 psd_fundamentals zero_axial_negative zero_growth
tension_stabilises table7_T=0t_bending table7_T=0t_total table7_T=1562.5t_bending
table7_T=1562.5t_total table7_T=3125t_bending table7_T=3125t_total table7_T=4687.5t_bending
table7_T=4687.5t_total more_cycles_under_tension axial_positive_1562 displacements_fall_1562
v_1562 u_1562 cycles_v_1562 cycles_u_1562 v_3125 u_doubles cycles_v_3125 cycles_u_same
stress_3125_text below_yield_all bending_falls total_falls_rises psd_axial_pair psd_axial_4hz
psd_transverse_pair psd_transverse_all modes_rise v_falls_from_zero u_sign abs_u_falls_rises
v_rises_at_high_tension feedback_bound feedback_lowers_v feedback_raises_u harmonic_v_same
harmonic_axial_affected harmonic_heave_falls harmonic_surge_unaffected
""".split()


@pytest.fixture(scope="module")
def study_all(tmp_path_factory):
    """``study all`` at 20 s per run, 2 seeds: every study, the ledger, the tables."""
    out = tmp_path_factory.mktemp("studies")
    outputs, rows = run_all(seeds=2, out=out, duration=20.0, workers=2)
    return out, outputs, rows


def test_the_ledger_has_every_claim_once_with_a_verdict_and_the_counts(study_all):
    out, _, rows = study_all
    assert [r.key for r in rows] == CLAIMS
    for r in rows:
        assert r.verdict in VERDICTS and r.where and r.paper and r.ours
        if r.verdict != REPRODUCED:
            assert r.reason, r.key
    md = (out / "ledger.md").read_text()
    c = counts(rows)
    assert sum(c.values()) == len(CLAIMS) > 80
    headline = (f"{len(rows)} claims: {c[REPRODUCED]} reproduced, {c[NOT_REPRODUCED]} not "
                f"reproduced, {c[NOT_REPRODUCIBLE]} not reproducible")
    assert headline in md and md.count("\n| ") == len(rows) + 2  # heading, rule, one per claim
    index = (out / "README.md").read_text()
    assert f"{len(rows)} in all, {c[REPRODUCED]} reproduced" in index
    assert len(list(csv.DictReader((out / "ledger.csv").open()))) == len(rows)
    # a claim that is arithmetic, not simulation, has the verdict the arithmetic gives
    by_key = {r.key: r for r in rows}
    assert by_key["pretension_share"].verdict == REPRODUCED
    assert by_key["table7_T=4687.5t_total"].verdict == NOT_REPRODUCIBLE  # below T/A = 503 MPa
    assert "503" in by_key["table7_T=4687.5t_total"].reason
    assert by_key["fourteen_nodes"].verdict == NOT_REPRODUCED


def test_study_all_writes_the_convergence_table_spectra_and_step_refinement(study_all):
    out, outputs, _ = study_all
    conv = (out / "convergence.md").read_text()
    assert "**0.0" in conv and "N = 14" in conv  # the default's column, in bold
    for name in STUDIES:
        md = (out / name / "summary.md").read_text()
        assert "## Step refinement" in md and (out / name / "spectra.png").stat().st_size > 5000
        assert md.count("\n| ") >= 2 * len(STUDIES[name]().cases)
    harmonic = (out / "harmonic" / "summary.md").read_text()
    assert "## Principal parametric resonance" in harmonic
    assert "## Which K reproduces which result" in (out / "lab_base_spring" / "summary.md"
                                                    ).read_text()


@pytest.mark.parametrize("name", sorted(STUDIES))
def test_study_writes_csv_figures_and_summary(study_all, name):
    tmp_path, outputs, _ = study_all
    res = outputs[name]
    folder = tmp_path / name
    rows = list(csv.DictReader((folder / "results.csv").open()))
    study = STUDIES[name]()
    assert len(rows) == 2 * len(study.cases)
    assert all(r["status"] == "ok" for r in rows)
    summary = list(csv.DictReader((folder / "summary.csv").open()))
    assert [r["case"] for r in summary] == [c.label for c in study.cases]
    assert (folder / "metrics.png").stat().st_size > 5000
    assert (folder / "tip_histories.png").stat().st_size > 5000
    md = (folder / "summary.md").read_text()
    assert ("The paper's trends" in md) == bool(study.trends)
    for text, ok, evidence in res["trends"]:
        assert text in md and isinstance(ok, bool) and evidence
    # the mean in summary.csv is the mean of the seeds in results.csv
    first = study.cases[0].label
    vals = [float(r["max_total_stress_pa"]) for r in rows if r["case"] == first]
    assert float(summary[0]["max_total_stress_mean_pa"]) == pytest.approx(np.mean(vals), rel=1e-8)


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
    bad = subprocess.run([sys.executable, "-m", "tlp_tether_sim", "sweep", "--param", "nodes",
                          "--values", "2,3", "--out", str(tmp_path / "b")], capture_output=True,
                         text=True, timeout=120)
    assert bad.returncode == 2 and "nodes" in bad.stderr
