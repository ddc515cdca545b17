"""Parameter sweeps over local processes or a Dask cluster.

A *task* is a plain dict (preset, parameter changes, tension law, duration, seed) so it pickles
to any worker; :func:`run_task` turns it into metrics. :func:`run_tasks` maps tasks over a
``concurrent.futures`` process pool (default) or, given a scheduler address, a
``dask.distributed`` cluster, and returns the results in task order either way.
"""

from __future__ import annotations

import math
import os
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path
from typing import Any, Iterable, Sequence

import numpy as np

from .analysis.spectra import psd, spectrum_peaks, variance_share_above
from .analysis.statistics import growth_ratio, mean_upcrossings
from .control import TensionLaw, make_law, run_law
from .analysis.design import fatigue_counter
from .files import count_limit, number, read_mapping
from .model import (RECORD_COLUMNS, ParameterError, SimulationError, Stepper,
                    TetherParameters, load_parameter_file, load_preset)
from .model.budget import check_memory, record_bytes, stepper_bytes
from .model.stepper import COLUMN
from .model.timestep import resolve_time_step
from .model.waves import sea_peak_frequency

#: Metrics of one run, with their units.
METRICS = {
    "max_abs_axial_displacement": "m", "max_abs_transverse_displacement": "m",
    "rms_axial_displacement": "m", "rms_transverse_displacement": "m",
    "mean_axial_displacement": "m",
    "max_total_stress": "Pa", "max_bending_stress": "Pa", "max_abs_axial_stress": "Pa",
    "axial_peak_frequency": "Hz", "transverse_peak_frequency": "Hz",
    "min_tension": "N", "max_tension": "N",
    "max_utilisation": "-", "min_effective_tension": "N", "max_effective_tension": "N",
    "max_abs_base_rotation": "rad", "max_abs_top_rotation": "rad",
    "axial_cycles": "-", "transverse_cycles": "-", "transverse_growth": "-",
    "axial_high_frequency_share": "-",
    "mean_transverse_displacement": "m", "total_stress_growth": "-",
    "axial_high_frequency_peak": "Hz", "axial_low_frequency_peak": "Hz", "psd_resolution": "Hz",
}

#: ``axial_high_frequency_share`` is the share of the variance of u(L) above this multiple of
#: the sea's spectral peak frequency, well above the wave band [-];
#: ``axial_high_frequency_peak`` the frequency of the PSD's highest value there, and
#: ``axial_low_frequency_peak`` that below it (the wave band and slower).
HIGH_FREQUENCY_MULTIPLE = 10.0


def make_task(*, preset: str, duration: float, seed: int, changes: dict[str, Any] | None = None,
              law: dict[str, Any] | None = None, label: str = "", keep_record: bool = False,
              control_period: float = 1.0, fatigue: bool = False,
              config: str | None = None, layout: str | None = None,
              hydrodynamics: str | None = None,
              second_order: bool | None = None,
              without: Sequence[str] = ()) -> dict[str, Any]:
    """One run: ``law`` is e.g. ``{"mode": "harmonic", "amplitude": 1e6, "omega": 6.0}``;
    ``fatigue`` adds the Miner damage at every node (streaming); ``config`` is a parameter
    file used instead of the preset. ``layout`` (a layout file) runs every tendon of it
    instead, ``changes`` on its base, with its ``hydrodynamics`` and ``second_order`` loads
    replaced where given and the tendons ``without`` removed (the damaged condition)
    (:func:`run_layout_task`; ``preset``, ``law`` and ``config`` unused)."""
    return {"preset": preset, "duration": float(duration), "seed": int(seed),
            "changes": dict(changes or {}), "law": dict(law or {}), "label": label,
            "keep_record": keep_record, "control_period": control_period, "fatigue": fatigue,
            "config": config, "layout": layout, "hydrodynamics": hydrodynamics,
            "second_order": second_order, "without": list(without)}


def run_parameters(p: TetherParameters, law_spec: dict[str, Any], changes: dict[str, Any]
                   ) -> tuple[TetherParameters, TensionLaw | None]:
    """The tension law of ``law_spec`` (None for none) and ``p`` with the step that resolves
    it (:func:`~tlp_tether_sim.model.timestep.resolve_time_step`; a ``time_step`` among
    ``changes`` is the user's and is refused rather than shortened)."""
    law = None
    if law_spec:
        spec = dict(law_spec)
        law = make_law(spec.pop("mode"), t0=spec.pop("t0", p.tension), t_min=p.tension_min,
                       t_max=p.tension_max, **spec)
    p, _ = resolve_time_step(p, law.content_hz if law else 0.0,
                             explicit="time_step" in changes)
    return p, law


def run_task(task: dict[str, Any]) -> dict[str, Any]:
    """Run one task; returns its metrics (and a decimated record when asked)."""
    if task.get("layout"):
        return run_layout_task(task)
    changes = {**task["changes"], "wave_seed": task["seed"]}
    if task.get("config"):
        p = load_parameter_file(task["config"], changes)
    else:
        p = load_preset(task["preset"], **changes)
    out: dict[str, Any] = {"label": task["label"], "seed": task["seed"], "status": "ok"}
    p, law = run_parameters(p, task["law"], task["changes"])
    out["time_step"] = p.time_step
    stepper = Stepper(p)
    counter = fatigue_counter(p) if task.get("fatigue") else None
    try:
        rec = run_law(stepper, law, task["duration"], control_period=task["control_period"],
                      fatigue=counter)
    except SimulationError as err:
        out.update({k: math.nan for k in METRICS}, status=f"diverged: {err}")
        return out
    t, u, v = rec.time, rec.tip_axial_displacement, rec.tip_transverse_displacement
    f, pu = psd(t, u)  # once each, for the peaks, the high-frequency share and the figures
    pv = psd(t, v)[1]
    f_high = HIGH_FREQUENCY_MULTIPLE * sea_peak_frequency(p)
    out.update({
        "max_abs_axial_displacement": float(np.max(np.abs(u))),
        "max_abs_transverse_displacement": float(np.max(np.abs(v))),
        "rms_axial_displacement": float(np.std(u)),
        "rms_transverse_displacement": float(np.std(v)),
        "mean_axial_displacement": float(np.mean(u)),
        "max_total_stress": float(rec.max_total_stress.max()),
        "max_bending_stress": float(rec.max_bending_stress.max()),
        "max_abs_axial_stress": float(np.max(np.abs(rec.max_axial_stress))),
        "axial_peak_frequency": spectrum_peaks(f, pu, 1)[0],
        "transverse_peak_frequency": spectrum_peaks(f, pv, 1)[0],
        "min_tension": float(rec.tension.min()), "max_tension": float(rec.tension.max()),
        "max_utilisation": float(rec.utilisation.max()),
        "min_effective_tension": float(rec.min_effective_tension.min()),
        "max_effective_tension": float(rec.max_effective_tension.max()),
        "max_abs_base_rotation": float(np.abs(rec.base_rotation).max()),
        "max_abs_top_rotation": float(np.abs(rec.top_rotation).max()),
        "axial_cycles": mean_upcrossings(u), "transverse_cycles": mean_upcrossings(v),
        "transverse_growth": growth_ratio(v),
        "axial_high_frequency_share": variance_share_above(f, pu, f_high),
        "mean_transverse_displacement": float(np.mean(v)),
        "total_stress_growth": growth_ratio(rec.max_total_stress),
        "axial_high_frequency_peak": (float(f[f >= f_high][np.argmax(pu[f >= f_high])])
                                      if np.any(f >= f_high) else math.nan),
        "axial_low_frequency_peak": spectrum_peaks(f[f < f_high], pu[f < f_high], 1)[0],
        "psd_resolution": float(f[1]),
    })
    if counter is not None:
        damage, _ = counter.result()
        out["damage_per_section"] = [float(d) for d in damage]
        out["simulated_duration"] = float(rec.time[-1] - rec.time[0]) + p.time_step
    if task["keep_record"]:
        out["psd"] = {"frequency": f, "axial": pu, "transverse": pv}
        every = max(1, len(rec) // 20000)
        out["record"] = rec[::every]
    return out


#: A layout run's extremes of every tendon (:func:`run_layout_task`'s ``tendon_extremes``):
#: name -> (record column, tail, unit, label); ``max_abs_tip_offset`` is the resultant of
#: the tip's in-plane and out-of-plane displacements.
TENDON_EXTREMES = {
    "max_total_stress": ("max_total_stress", "max", "Pa", "max total stress"),
    "max_utilisation": ("utilisation", "max", "-", "max utilisation"),
    "max_effective_tension": ("max_effective_tension", "max", "N", "max effective tension"),
    "min_effective_tension": ("min_effective_tension", "min", "N", "min effective tension"),
    "max_abs_tip_offset": ("", "max", "m", "max tip offset"),
}
#: A coupled layout run's extremes of the platform (``platform_extremes``): name -> (tail,
#: unit, label).
PLATFORM_EXTREMES = {
    "max_horizontal_offset": ("max", "m", "max horizontal offset, (surge^2 + sway^2)^0.5"),
    "min_heave": ("min", "m", "min heave"),
    "max_tilt": ("max", "rad", "max tilt, (roll^2 + pitch^2)^0.5"),
}


def _tendon_extremes(rows: np.ndarray) -> dict[str, float]:
    """:data:`TENDON_EXTREMES` of one tendon's rows (S, len(RECORD_COLUMNS)); a broken
    tendon's rows after its release are NaN and left out."""
    out = {}
    for name, (column, tail, _, _) in TENDON_EXTREMES.items():
        if column:
            values = rows[:, COLUMN[column]]
        else:
            values = np.hypot(rows[:, COLUMN["tip_transverse_displacement"]],
                              rows[:, COLUMN["tip_out_of_plane_displacement"]])
        out[name] = float(np.nanmax(values) if tail == "max" else np.nanmin(values))
    return out


def _platform_extremes(rows: np.ndarray) -> dict[str, float]:
    """:data:`PLATFORM_EXTREMES` of the platform's rows (S, len(PLATFORM_COLUMNS))."""
    from .model.coupled_platform import PLATFORM_COLUMNS

    c = {n: rows[:, i] for i, n in enumerate(PLATFORM_COLUMNS)}
    return {"max_horizontal_offset": float(np.hypot(c["surge"], c["sway"]).max()),
            "min_heave": float(c["heave"].min()),
            "max_tilt": float(np.hypot(c["roll"], c["pitch"]).max())}


def run_layout_task(task: dict[str, Any]) -> dict[str, Any]:
    """Run a layout task (:func:`make_task` with ``layout``): every tendon's Miner damage at
    every section (``damage_per_section``: name -> list), the time counted, per tendon
    its largest utilisation and least top tension, its :data:`TENDON_EXTREMES`
    (``tendon_extremes``: name -> dict) and slack events (``slack_events``: name -> count),
    and a coupled platform's :data:`PLATFORM_EXTREMES` (``platform_extremes``, else None);
    ``status`` names a divergence."""
    from .layout_run import run_layout
    from .model.layout import Layout

    layout = Layout.load(task["layout"], {**task["changes"], "wave_seed": task["seed"]},
                         hydrodynamics=task.get("hydrodynamics"),
                         second_order_loads=task.get("second_order"))
    if task.get("without"):
        layout = layout.without(*task["without"])
    out: dict[str, Any] = {"label": task["label"], "seed": task["seed"], "status": "ok",
                           "layout": task["layout"], "time_step": layout.base.time_step,
                           "second_order_loads": layout.second_order_loads,
                           "without": list(task.get("without", ()))}
    run = run_layout(layout, task["duration"])
    if run.error is not None:
        out["status"] = f"diverged: {run.error}"
        return out
    out["damage_per_section"] = {n: [float(d) for d in v]
                                 for n, v in run.damage_per_section().items()}
    out["simulated_duration"] = run.simulated_duration
    rows = {n: np.vstack([b.tendons[n] for b in run.blocks]) for n in layout.names}
    out["max_utilisation"] = {n: float(r[:, COLUMN["utilisation"]].max())
                              for n, r in rows.items()}
    out["min_tension"] = {n: float(r[:, COLUMN["tension"]].min()) for n, r in rows.items()}
    out["tendon_extremes"] = {n: _tendon_extremes(r) for n, r in rows.items()}
    out["slack_events"] = {n: len(c.events) for n, c in run.slack.items()}
    out["platform_extremes"] = (
        _platform_extremes(np.vstack([b.platform for b in run.blocks]))
        if run.blocks and run.blocks[0].platform is not None else None)
    return out


def _progress(total: int, desc: str, enabled: bool):
    if not enabled:
        return None
    from tqdm import tqdm

    return tqdm(total=total, desc=desc, unit="run")


def run_tasks(tasks: Sequence[dict[str, Any]], *, workers: int | None = None,
              dask_address: str | None = None, progress: bool = False,
              desc: str = "sweep") -> list[dict[str, Any]]:
    """Results of ``tasks`` in order, computed in parallel.

    Parameters
    ----------
    workers : int, optional
        Local processes (default: CPU count); 1 runs in this process.
    dask_address : str, optional
        Scheduler address (``tcp://host:8786``) or a ``dask.distributed.Client``: run there.
    """
    results: list[dict[str, Any] | None] = [None] * len(tasks)
    bar = _progress(len(tasks), desc, progress)
    if dask_address is not None:
        from dask.distributed import Client
        from dask.distributed import as_completed as dask_completed

        client = dask_address if isinstance(dask_address, Client) else Client(dask_address)
        try:
            futures = client.map(run_task, list(tasks), pure=False)
            index = {f.key: i for i, f in enumerate(futures)}
            for fut in dask_completed(futures):
                results[index[fut.key]] = fut.result()
                if bar:
                    bar.update()
        finally:
            if client is not dask_address:
                client.close()
    elif (workers or os.cpu_count() or 1) == 1:
        for i, task in enumerate(tasks):
            results[i] = run_task(task)
            if bar:
                bar.update()
    else:
        with ProcessPoolExecutor(max_workers=workers) as pool:
            futures = {pool.submit(run_task, task): i for i, task in enumerate(tasks)}
            for fut in as_completed(futures):
                results[futures[fut]] = fut.result()
                if bar:
                    bar.update()
    if bar:
        bar.close()
    return results  # type: ignore[return-value]


def aggregate(results: Iterable[dict[str, Any]],
              labels: Sequence[str]) -> dict[str, dict[str, Any]]:
    """Mean, standard deviation, min and max over seeds of every metric, per label.

    Raises
    ------
    ParameterError
        If two cases share a label: their runs would be merged into one case.
    """
    unique_labels(labels, "case")
    by_label: dict[str, list[dict[str, Any]]] = {label: [] for label in labels}
    for r in results:
        by_label[r["label"]].append(r)
    out = {}
    for label, rows in by_label.items():
        agg: dict[str, Any] = {"seeds": len(rows),
                               "diverged": sum(r["status"] != "ok" for r in rows)}
        for m in METRICS:
            vals = np.array([r[m] for r in rows if r["status"] == "ok"], dtype=float)
            agg[m] = {"mean": float(vals.mean()) if vals.size else math.nan,
                      "std": float(vals.std(ddof=1)) if vals.size > 1 else 0.0,
                      "min": float(vals.min()) if vals.size else math.nan,
                      "max": float(vals.max()) if vals.size else math.nan}
        out[label] = agg
    return out


def unique_labels(labels: Sequence[str], what: str) -> None:
    """Refuse a repeated label (the results of a sweep, a study, a scatter diagram are keyed
    by it); linear in the number of labels."""
    seen: set[str] = set()
    for label in labels:
        if label in seen:
            raise ParameterError(f"duplicate {what} {label!r}: each {what} keys its own "
                                 "results; give each a different value or name")
        seen.add(label)


#: Most cases of a sweep, and most runs (cases x seeds) of one command.
MAX_CASES = 1000
MAX_RUNS = 10_000


def parse_values(text: str) -> list[float]:
    """``"9,12,15"`` or ``"start:stop:count"`` (inclusive linspace) as numbers.

    Raises
    ------
    ParameterError
        Naming the text: not numbers, not finite, or more than :data:`MAX_CASES` values.
    """
    where = f"--values {text!r}"
    try:
        if ":" in text:
            a, b, n = text.split(":")
            start, stop, count = float(a), float(b), int(n)
        else:
            values = [float(x) for x in text.split(",") if x.strip()]
    except ValueError:
        raise ParameterError(f"{where}: expected 'a,b,c' or 'start:stop:count' of numbers"
                             ) from None
    if ":" in text:
        if not 1 <= count <= MAX_CASES:
            raise ParameterError(f"{where}: count {count} is outside [1, {MAX_CASES}]")
        values = [float(x) for x in np.linspace(start, stop, count)]
    if not all(math.isfinite(v) for v in values):
        raise ParameterError(f"{where}: values must be finite")
    if len(values) > MAX_CASES:
        raise ParameterError(f"{where}: {len(values)} values, more than the limit of "
                             f"{MAX_CASES}")
    return values


#: Keys of a sweep file (``sweep --file``).
SWEEP_KEYS = ("preset", "param", "values", "seeds", "duration", "set")


def read_sweep_file(path: str | Path) -> dict[str, Any]:
    """A sweep file: ``param`` (a name), ``values`` (a list of numbers or words, or
    ``'start:stop:count'``), optional ``preset``, ``seeds`` (whole, >= 1), ``duration`` [s]
    and ``set`` (a mapping of fixed parameters); checked, keys as in :data:`SWEEP_KEYS`.

    Raises
    ------
    ParameterError
        One line naming the file, the key and the value.
    """
    where = f"sweep file {path}"
    doc = read_mapping(path, where, "a mapping with 'param' and 'values'")
    unknown = sorted(map(str, set(doc) - set(SWEEP_KEYS)))
    if unknown:
        raise ParameterError(f"{where}: unknown key(s) {', '.join(unknown)}; known: "
                             + ", ".join(SWEEP_KEYS))
    out: dict[str, Any] = {}
    for key in ("preset", "param"):
        if key in doc:
            if not isinstance(doc[key], str) or not doc[key]:
                raise ParameterError(f"{where}: '{key}' must be a name")
            out[key] = doc[key]
    if "values" in doc:
        values = doc["values"]
        if isinstance(values, str):
            values = parse_values(values)
        if not isinstance(values, list) or not values:
            raise ParameterError(f"{where}: 'values' must be a non-empty list or "
                                 "'start:stop:count'")
        count_limit(values, MAX_CASES, where, "values")
        for v in values:
            if not isinstance(v, (int, float, str)) or (
                    isinstance(v, float) and not math.isfinite(v)):
                raise ParameterError(f"{where}: value {repr(v)[:40]} is not a finite number "
                                     "or a word")
        out["values"] = values
    if "seeds" in doc:
        out["seeds"] = number(doc["seeds"], f"{where}: seeds", low=1, high=MAX_CASES,
                              integer=True)
    if "duration" in doc:
        out["duration"] = number(doc["duration"], f"{where}: duration [s]", low=0.0,
                                 low_open=True, high=30 * 86400.0)
    if "set" in doc:
        if not isinstance(doc["set"], dict):
            raise ParameterError(f"{where}: 'set' must be a mapping of parameter: value")
        out["set"] = {str(k): v for k, v in doc["set"].items()}
    return out


def task_bytes(task: dict[str, Any]) -> int:
    """Peak memory of :func:`run_task` of ``task`` [bytes]: its stepper, and its records
    kept whole for the metrics (with their copy when joined, and the spectra); a layout
    task's :func:`~.layout_run.layout_run_bytes`."""
    changes = {**task["changes"], "wave_seed": task["seed"]}
    if task.get("layout"):
        from .layout_run import layout_run_bytes
        from .model.layout import Layout

        layout = Layout.load(task["layout"], changes)
        return layout_run_bytes(layout.without(*task["without"]) if task.get("without")
                                else layout, task["duration"])
    p = (load_parameter_file(task["config"], changes) if task.get("config")
         else load_preset(task["preset"], **changes))
    p, _ = run_parameters(p, task["law"], task["changes"])
    steps = int(round(task["duration"] / p.time_step))
    return stepper_bytes(p) + 3 * record_bytes(steps, len(RECORD_COLUMNS))


def check_run_count(count: int) -> None:
    """Refuse more than :data:`MAX_RUNS` runs (before their tasks are built)."""
    if count > MAX_RUNS:
        raise ParameterError(f"{count} runs (cases x seeds), more than the limit of {MAX_RUNS}")


def check_tasks(tasks: Sequence[dict[str, Any]], *, workers: int | None = None) -> None:
    """Refuse a set of runs beyond :data:`MAX_RUNS` or whose largest task, times the processes
    that run at once, exceeds the memory budget (:mod:`.model.budget`), before any runs."""
    check_run_count(len(tasks))
    if not tasks:
        return
    parallel = min(len(tasks), workers or os.cpu_count() or 1)
    largest = max(tasks, key=lambda t: t["duration"])  # the records grow with the duration
    check_memory(task_bytes(largest) * parallel,
                 f"{parallel} run(s) at once of {largest['duration']:g} s each")
