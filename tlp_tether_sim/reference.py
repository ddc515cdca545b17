"""The reference run of the paper's studies, and the check that the committed one is current.

``study all`` (:func:`run_all`) runs every study from both starts into a folder, then
:func:`rebuild` writes the mesh-convergence table, the ledger and the index from what the
studies wrote there (their CSVs, read back). The committed reference is ``docs/studies``.

:func:`check` compares the committed files with what the code makes of them, cheaply: every
study's ``summary.md`` and ``summary.csv``, the ledger, the index and the mesh table rebuilt
from the committed CSVs, and :data:`SAMPLE` (one run of each study) re-run and compared with
its committed row. A stale row, a changed rule or a model whose results moved fails it.
``scripts/check_ledger.py`` runs it (``--full``: every run again, the slow job).
"""

from __future__ import annotations

import math
import tempfile
from pathlib import Path
from typing import Any

from .convergence import convergence_markdown, write_convergence
from .ledger import INPUT, ROW_VERDICTS, Row, build_ledger, counts, write_ledger
from .studies import (START_NAMES, STATIC, STUDIES, UNDEFORMED, StudyResults, run_study,
                      start_changes, write_summary)
from .sweep import METRICS, make_task, run_tasks

#: The committed reference run.
DOCS = Path(__file__).resolve().parents[1] / "docs" / "studies"
#: The figures a study writes (listed at the end of its summary).
FIGURES = ("metrics.png", "tip_histories.png", "spectra.png")
#: Runs :func:`check` repeats, (study, case, start) at seed 1: one per study, about 40 CPU s
#: in all (the lab beam's paper's start, 16 500 steps a second, is most of it).
SAMPLE = (("lab_tension", "100B", UNDEFORMED), ("tether_hs", "Hs=20m", STATIC),
          ("tether_tension", "T=1562.5t", UNDEFORMED), ("feedback", "feedback", STATIC),
          ("harmonic", "w=15", UNDEFORMED), ("lab_base_spring", "K=inf", STATIC),
          ("methods", "N=14", STATIC))
#: Relative difference a repeated run's metric may have from its committed row (the CSVs hold
#: 9 digits; another CPU may vectorise the compiled sums in another order).
RERUN_RTOL = 1e-6
#: (study, metric) of the committed runs known to be stale, and the change that moved them.
#: :func:`rerun` reports a difference there apart (``known``), not as stale, and
#: ``test/test_ledger_rebuild.py`` checks that each entry still differs: re-run the study
#: (``study NAME --seeds 3 --out docs/studies``, then ``scripts/check_ledger.py --write``) and
#: remove its entry. No row of the ledger reads these metrics.
KNOWN_STALE: dict[tuple[str, str], str] = {}


def load_results(folder: str | Path) -> dict[str, StudyResults]:
    """Every study's results as written in ``folder``/name."""
    return {name: StudyResults(make(), Path(folder) / name) for name, make in STUDIES.items()}


def rebuild(folder: str | Path) -> list[Row]:
    """Every study's summary, the mesh table, the ledger and the index of ``folder``, from its
    studies' CSVs."""
    folder = Path(folder)
    results = load_results(folder)
    for name, r in results.items():
        write_summary(folder / name, r, [f for f in FIGURES if (folder / name / f).exists()])
    write_convergence(folder)
    rows = build_ledger(results)
    seeds = len(next(iter(results.values())).seeds)
    write_ledger(folder, rows, seeds=seeds)
    (folder / "README.md").write_text(index_markdown(results, rows))
    return rows


def run_all(*, seeds: int = 3, out: str | Path = "out", duration: float | None = None,
            workers: int | None = None, dask_address: str | None = None,
            progress: bool = False, refinement: bool = True) -> tuple[dict[str, Any], list[Row]]:
    """Every study from both starts, then :func:`rebuild`.

    Returns
    -------
    outputs : dict
        Study name -> the output of :func:`~tlp_tether_sim.studies.run_study`.
    rows : list of tlp_tether_sim.ledger.Row
        The ledger.
    """
    outputs = {name: run_study(name, seeds=seeds, out=out, duration=duration, workers=workers,
                               dask_address=dask_address, progress=progress,
                               refinement=refinement) for name in STUDIES}
    return outputs, rebuild(out)


def index_markdown(results: dict[str, StudyResults], rows: list[Row]) -> str:
    """The index of ``study all``: the ledger's counts first, then each study."""
    from ._version import __version__

    claims = [r for r in rows if not r.method]
    c, m = counts(claims), counts([r for r in rows if r.method])
    any_r = next(iter(results.values()))
    durations = sorted({f"{r.study.preset} {r.duration:g} s" for r in results.values()})
    lines = ["# The paper's studies: a reference run", "",
             f"Made with `python -m tlp_tether_sim study all --seeds {len(any_r.seeds)} --out "
             f"docs/studies` (tlp_tether_sim {__version__}; seeds 1-{len(any_r.seeds)}; runs: "
             f"{', '.join(durations)}; N = {any_r.nodes} nodes, converged: "
             "[`convergence.md`](convergence.md)), every case from the "
             + " and from the ".join(START_NAMES[s] for s in any_r.starts)
             + ". `python scripts/check_ledger.py` checks that every file here is what the "
             "code makes of the committed runs (`--full`: runs them all again).", "",
             f"**The paper's claims ([`ledger.md`](ledger.md)): {len(claims)} results, "
             + ", ".join(f"{c[v]} {v}" for v in ROW_VERDICTS if v in c and c[v]
                         and v != INPUT)
             + f", {c[INPUT]} input (set our tip mass); {sum(m.values())} method statements, "
             + ", ".join(f"{m[v]} {v}" for v in ROW_VERDICTS if m.get(v)) + ".**", "",
             "Each study folder holds `summary.md` (ours from each start beside the paper's "
             "values, the trends it checks, the step-refinement table), `summary.csv`, "
             "`results.csv` (one row per run), `refinement.csv`, `metrics.png`, "
             "`tip_histories.png` and `spectra.png` (PSDs with the natural frequencies "
             "marked).", "",
             "| study | what | its trends: reproduced from the decisive start |",
             "| --- | --- | --- |"]
    if KNOWN_STALE:
        lines[-2:-2] = ["Not re-run since a change that moved them (no row of the ledger reads "
                        "them): " + "; ".join(f"`{s}/results.csv` {m}: {why}"
                                              for (s, m), why in KNOWN_STALE.items()) + ".", ""]
    for name, r in results.items():
        start = r.study.decisive_start if r.study.decisive_start in r.starts else r.starts[0]
        verdicts = [t.check(r, start).verdict() for t in r.study.trends.values()]
        shown = sum(v == "reproduced" for v in verdicts)
        lines.append(f"| [`{name}`]({name}/summary.md) | {r.study.title} | "
                     + (f"{shown} of {len(verdicts)} ({START_NAMES[start]})" if verdicts
                        else "evidence for the ledger") + " |")
    return "\n".join(lines + [""])


def _same(a: float, b: float) -> bool:
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    return abs(a - b) <= RERUN_RTOL * max(abs(a), abs(b))


def rerun(folder: str | Path, sample=SAMPLE, *, workers: int | None = None,
          known: list[tuple[str, str, str]] | None = None) -> list[str]:
    """``sample`` runs again, each compared with its committed row; the differences found,
    but those of :data:`KNOWN_STALE`, which go to ``known`` as (study, metric, difference)."""
    results = load_results(folder)
    tasks = []
    for name, case, start in sample:
        r = results[name]
        c = r.study.case(case)
        tasks.append(make_task(preset=r.study.preset, duration=r.duration, seed=1, law=c.law,
                               changes={**c.changes, **start_changes(start)}, label=case))
    out = []
    for (name, case, start), got in zip(sample, run_tasks(tasks, workers=workers)):
        row = next(x for x in results[name].runs
                   if x["case"] == case and x["start"] == start and x["seed"] == 1)
        if got["status"] != row["status"]:
            out.append(f"{name}/{case}/{start}: status {got['status']!r}, committed "
                       f"{row['status']!r}")
        for m in METRICS:
            if not _same(float(f"{got[m]:.9g}"), row[m]):
                line = f"{name}/{case}/{start}: {m} = {got[m]:.9g}, committed {row[m]:.9g}"
                if (name, m) not in KNOWN_STALE:
                    out.append(line)
                elif known is not None:
                    known.append((name, m, line))
    return out


def check(folder: str | Path = DOCS, *, sample=SAMPLE, workers: int | None = None,
          full: bool = False, known: list[tuple[str, str, str]] | None = None) -> list[str]:
    """What in ``folder`` differs from what the code makes: the summaries, the mesh table,
    the ledger and the index rebuilt from its CSVs, and ``sample`` re-run (``full``: every
    run of every study again, into a temporary folder). Empty when all is current but
    :data:`KNOWN_STALE` (its differences go to ``known``, see :func:`rerun`)."""
    folder = Path(folder)
    diffs = []
    results = load_results(folder)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        for name, r in results.items():
            write_summary(tmp / name, r, [f for f in FIGURES if (folder / name / f).exists()])
            for f in ("summary.md", "summary.csv"):
                if (tmp / name / f).read_text() != (folder / name / f).read_text():
                    diffs.append(f"{name}/{f}")
        if convergence_markdown() != (folder / "convergence.md").read_text():
            diffs.append("convergence.md")
        rows = build_ledger(results)
        write_ledger(tmp, rows, seeds=len(next(iter(results.values())).seeds))
        for f in ("ledger.md", "ledger.csv"):
            if (tmp / f).read_text() != (folder / f).read_text():
                diffs.append(f)
        if index_markdown(results, rows) != (folder / "README.md").read_text():
            diffs.append("README.md")
        if full:
            seeds = len(next(iter(results.values())).seeds)
            run_all(seeds=seeds, out=tmp / "full", workers=workers)
            for name in STUDIES:
                for f in ("results.csv", "refinement.csv"):
                    if (tmp / "full" / name / f).read_text() != (folder / name / f).read_text():
                        diffs.append(f"{name}/{f} (full run)")
            for f in ("ledger.md", "ledger.csv", "README.md"):
                if (tmp / "full" / f).read_text() != (folder / f).read_text():
                    diffs.append(f"{f} (full run)")
    if sample and not full:
        diffs += rerun(folder, sample, workers=workers, known=known)
    return diffs
