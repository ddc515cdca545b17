"""Design assessments over many runs: storm extremes and fatigue life (no rclpy).

``python -m tlp_tether_sim assess storm``: K seeds of a storm (3 h by default); the per-seed
maxima of the total stress, the effective tension and the tip offset, and the per-seed minima of
the effective tension, are fitted with a Gumbel distribution (``scipy.stats.gumbel_r``, and
``gumbel_l`` for minima). The most probable maximum (MPM) is the fit's mode, its location;
the chosen percentile is its quantile. The fit's goodness is shown by the Kolmogorov-Smirnov
statistic (its p-value is optimistic, because the parameters come from the same data) and by
the correlation coefficient of the Gumbel probability plot (``scipy.stats.probplot``).

``assess storm --layout FILE [--without NAME]``: the storms run on the whole layout, every
tendon's extremes (and the platform's offset, set-down and tilt) fitted the same way, the
governing tendon of each quantity named; ``--without`` removes tendons (the damaged
condition: the code check's ``design_condition`` ``damaged``, the damaged statics beside).

``python -m tlp_tether_sim assess fatigue --scatter FILE``: every sea state of a scatter
diagram is run (a JONSWAP sea of its Hs and Tp, DNV-RP-C205 3.5.5, with the file's
``peak_enhancement``; a state without Tp is the Pierson-Moskowitz sea of its Hs), rainflow and
Miner at every section (streaming), and the damages are combined by each sea state's share of
the year: D_year = sum_i f_i (T_year / T_sim,i) D_i. The fatigue life
is 1 / D_year at the most damaged section, the design life that divided by the design fatigue
factor (DNV-RP-C203 S-N curve, SCF and DFF as parameters).

``assess fatigue --layout FILE --scatter FILE [--hydrodynamics FILE] [--second-order
on|off|both]``: every sea state is run on the whole layout (its coupled platform as the file
or the options say), every tendon counted as above and its damage combined the same way; with
``both`` each state runs twice on the same seas, without and with the sum-frequency wave loads
of the panel-data hull, and each tendon's damage ratio (with / without, each at its most
damaged section) is reported beside its two lives.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from scipy import stats

from .analysis.design import SECONDS_PER_YEAR
from .analysis.fatigue import sn_curve
from .files import count_limit, number, read_mapping
from .model import Beam, ParameterError, SimulationError, TetherParameters
from .sweep import check_run_count, check_tasks, make_task, run_tasks

if TYPE_CHECKING:
    from .model.layout import Layout

#: The storm quantities: record metric, unit, which tail ("max" or "min"), label.
STORM_QUANTITIES = (
    ("max_total_stress", "Pa", "max", "max total stress"),
    ("max_effective_tension", "N", "max", "max effective tension"),
    ("min_effective_tension", "N", "min", "min effective tension"),
    ("max_abs_transverse_displacement", "m", "max", "max tip offset, abs v(L)"),
)


def gumbel_fit(values: np.ndarray, *, tail: str = "max",
               percentile: float = 0.9) -> dict[str, Any]:
    """Fit a Gumbel distribution to per-seed extremes.

    Parameters
    ----------
    values : ndarray, shape (K,)
        One extreme per seed (maxima for ``tail="max"``, minima for ``"min"``).
    tail : str
        ``"max"`` (gumbel_r) or ``"min"`` (gumbel_l).
    percentile : float
        Non-exceedance probability of the reported quantile (for minima: the probability of
        not falling below it).

    Returns
    -------
    dict
        ``location``, ``scale``, ``mpm`` (the mode), ``quantile``, ``ks_statistic``,
        ``ks_pvalue``, ``probplot_r``, ``samples``.
    """
    values = np.asarray(values, dtype=float)
    if values.size < 3 or not np.all(np.isfinite(values)):
        raise ValueError(f"a Gumbel fit needs at least 3 finite extremes, got {values.size}")
    dist = stats.gumbel_r if tail == "max" else stats.gumbel_l
    loc, scale = dist.fit(values)
    q = dist.ppf(percentile if tail == "max" else 1.0 - percentile, loc, scale)
    ks = stats.kstest(values, dist.cdf, args=(loc, scale))
    (_, _), (_, _, r) = stats.probplot(values, dist=dist)
    return {"location": float(loc), "scale": float(scale), "mpm": float(loc),
            "quantile": float(q), "percentile": percentile, "ks_statistic": float(ks.statistic),
            "ks_pvalue": float(ks.pvalue), "probplot_r": float(r), "samples": values.tolist()}


def _run_storms(tasks: list[dict[str, Any]], *, workers: int | None,
                dask_address: str | None, progress: bool) -> list[dict[str, Any]]:
    """The storms' results (:func:`~.sweep.run_tasks`), refused before they run beyond the
    budgets; any that diverged stop the assessment, naming the first."""
    check_tasks(tasks, workers=workers)
    results = run_tasks(tasks, workers=workers, dask_address=dask_address, progress=progress,
                        desc="storm")
    failed = [r for r in results if r["status"] != "ok"]
    if failed:
        raise SimulationError(f"{len(failed)} of {len(tasks)} storms diverged; seed "
                              f"{failed[0]['seed']}: {failed[0]['status']}")
    return results


def storm(*, preset: str, config: str | None, changes: dict[str, Any], duration: float, seeds: int,
          percentile: float, workers: int | None = None, dask_address: str | None = None,
          progress: bool = False) -> dict[str, Any]:
    """Run ``seeds`` storms and fit the extremes (see the module docstring)."""
    check_run_count(seeds)
    results = _run_storms([make_task(preset=preset, config=config, duration=duration, seed=seed,
                                     changes=changes, label="storm")
                           for seed in range(1, seeds + 1)],
                          workers=workers, dask_address=dask_address, progress=progress)
    out: dict[str, Any] = {"duration_s": duration, "seeds": seeds, "percentile": percentile,
                           "quantities": {}}
    for metric, unit, tail, label in STORM_QUANTITIES:
        fit = gumbel_fit(np.array([r[metric] for r in results]), tail=tail,
                         percentile=percentile)
        out["quantities"][metric] = {"unit": unit, "tail": tail, "label": label, **fit}
    return out


def storm_layout(layout_path: str, changes: dict[str, Any], without: tuple[str, ...] = ()
                 ) -> tuple["Layout", "Layout", dict[str, Any]]:
    """The intact layout of a storm assessment, the one that runs (``without`` its lost
    tendons: refused unless the platform is coupled and the names are its tendons'), and the
    changes of its base (``design_condition`` ``damaged`` with ``without``, unless given)."""
    from .model.layout import Layout

    if without and "design_condition" not in changes:
        changes = {**changes, "design_condition": "damaged"}
    intact = Layout.load(layout_path, changes)
    if without and not intact.coupled:
        raise ParameterError(f"--without {', '.join(without)}: layout {layout_path!r} has a "
                             f"{intact.platform} platform; the damaged condition needs a "
                             "coupled one (platform: coupled, a hull)")
    return intact, (intact.without(*without) if without else intact), changes


def layout_storm(layout_path: str, *, changes: dict[str, Any], without: tuple[str, ...] = (),
                 duration: float, seeds: int, percentile: float, workers: int | None = None,
                 dask_address: str | None = None, progress: bool = False) -> dict[str, Any]:
    """Storm extremes of every tendon of a layout and of its platform: ``seeds`` storms on
    the whole layout of ``layout_path`` (:func:`~.sweep.run_layout_task`), the per-seed
    extremes of each tendon (:data:`~.sweep.TENDON_EXTREMES`) and of a coupled platform
    (:data:`~.sweep.PLATFORM_EXTREMES`) fitted as :func:`storm`'s.

    ``without`` (tendon names) is the damaged condition of API RP 2T and DNV-OS-C105: the
    storm on the platform held by the tendons left (a coupled layout only), with the code
    check's ``design_condition`` ``damaged`` unless ``changes`` give one, and the damaged
    statics (:func:`~.model.damaged.damaged_condition`) beside the extremes.

    Returns
    -------
    dict
        ``duration_s``, ``seeds``, ``percentile``, ``layout``, ``layout_name``, ``without``,
        ``design_condition``, ``quantities`` (metric -> unit, tail, label), ``tendons`` (per
        tendon ``name``, ``x_m``, ``y_m``, ``slack_events`` over all seeds and per metric
        :func:`gumbel_fit`'s values), ``governing_tendon`` (metric -> name: the largest MPM
        of a maximum, the least of a minimum), ``platform`` (metric -> unit, tail, label and
        the fit; None for a prescribed platform) and with ``without`` ``damaged``
        (:meth:`~.model.damaged.DamagedCondition.to_dict`).
    """
    from .sweep import PLATFORM_EXTREMES, TENDON_EXTREMES

    check_run_count(seeds)
    without = tuple(without)
    intact, layout, changes = storm_layout(layout_path, changes, without)
    results = _run_storms([make_task(preset="", layout=str(layout_path), duration=duration,
                                     seed=seed, changes=changes, label="storm", without=without)
                           for seed in range(1, seeds + 1)],
                          workers=workers, dask_address=dask_address, progress=progress)
    tendons = []
    for t in layout.tendons:
        row: dict[str, Any] = {"name": t.name, "x_m": t.x, "y_m": t.y, "slack_events": sum(
            r["slack_events"][t.name] for r in results)}
        for metric, (_, tail, _, _) in TENDON_EXTREMES.items():
            row[metric] = gumbel_fit(np.array([r["tendon_extremes"][t.name][metric]
                                               for r in results]),
                                     tail=tail, percentile=percentile)
        tendons.append(row)
    governing = {metric: (max if tail == "max" else min)(
        tendons, key=lambda r, m=metric: r[m]["mpm"])["name"]
        for metric, (_, tail, _, _) in TENDON_EXTREMES.items()}
    platform = None
    if results[0]["platform_extremes"] is not None:
        platform = {metric: {"unit": unit, "tail": tail, "label": label, **gumbel_fit(
            np.array([r["platform_extremes"][metric] for r in results]), tail=tail,
            percentile=percentile)} for metric, (tail, unit, label) in PLATFORM_EXTREMES.items()}
    out: dict[str, Any] = {
        "duration_s": duration, "seeds": seeds, "percentile": percentile,
        "layout": str(layout_path), "layout_name": layout.name, "without": list(without),
        "design_condition": layout.base.design_condition,
        "quantities": {metric: {"unit": unit, "tail": tail, "label": label}
                       for metric, (_, tail, unit, label) in TENDON_EXTREMES.items()},
        "tendons": tendons, "governing_tendon": governing, "platform": platform}
    if without:
        from .model.damaged import damaged_condition

        out["damaged"] = damaged_condition(intact, without).to_dict()
    return out


def layout_storm_plots(result: dict[str, Any]) -> dict[str, dict[str, Any]]:
    """:func:`layout_storm`'s fits to draw: each tendon quantity of its governing tendon,
    then the platform's (as :func:`storm`'s ``quantities``)."""
    out = {}
    for metric, q in result["quantities"].items():
        name = result["governing_tendon"][metric]
        row = next(t for t in result["tendons"] if t["name"] == name)
        out[metric] = {**q, **row[metric], "label": f"{q['label']}, {name}"}
    for metric, q in (result["platform"] or {}).items():
        out[f"platform_{metric}"] = q
    return out


def plot_storm(result: dict[str, Any], path: Path,
               quantities: dict[str, dict[str, Any]] | None = None) -> Path:
    """Gumbel probability plots of the per-seed extremes with the fitted line (PNG), of
    ``quantities`` (None: ``result["quantities"]``), two to a row."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    quantities = result["quantities"] if quantities is None else quantities
    rows = (len(quantities) + 1) // 2
    fig, axes = plt.subplots(rows, 2, figsize=(10, 4 * rows), squeeze=False)
    for ax in axes.ravel()[len(quantities):]:
        ax.set_visible(False)
    for ax, (metric, q) in zip(axes.ravel(), quantities.items()):
        dist = stats.gumbel_r if q["tail"] == "max" else stats.gumbel_l
        stats.probplot(q["samples"], dist=dist, plot=ax)
        ax.set_title(f"{q['label']} [{q['unit']}]: MPM {q['mpm']:.4g}, r = {q['probplot_r']:.3f}, "
                     f"KS p = {q['ks_pvalue']:.2f}", fontsize=9)
    fig.suptitle(f"Gumbel probability plots, {result['seeds']} seeds of "
                 f"{result['duration_s']:g} s")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


# ---- fatigue over a scatter diagram -------------------------------------------------------------
_SEA_KEYS = {"significant_wave_height", "peak_period", "probability", "hours_per_year", "name"}
_FILE_KEYS = {"curve", "stress_concentration_factor", "design_fatigue_factor", "duration",
              "seeds", "sea_states", "description", "peak_enhancement"}


#: Most sea states of a scatter diagram, and most seeds per state (each state x seed is a run).
MAX_SEA_STATES = 1000
MAX_SEEDS = 1000


def read_scatter(path: Path) -> dict[str, Any]:
    """A scatter-diagram file, checked: every sea state has a unique name (the results are
    keyed by it), a finite Hs >= 0, an optional Tp, and either ``probability`` (fraction of
    the year) or ``hours_per_year``; the shares add up to at most one year; whole seeds >= 1.

    Raises
    ------
    ParameterError
        One line naming the file, the sea state and the value (a :class:`~.files.FileError`
        for a file that cannot be read or is beyond the limits of :mod:`.files`).
    """
    where = f"scatter file {path}"
    doc = read_mapping(path, where, "a mapping with a non-empty list 'sea_states'")
    raw = doc.get("sea_states")
    if not isinstance(raw, list) or not raw:
        raise ParameterError(f"{where}: expected a mapping with a non-empty list 'sea_states'")
    count_limit(raw, MAX_SEA_STATES, where, "sea states")
    unknown = sorted(map(str, set(doc) - _FILE_KEYS))
    if unknown:
        raise ParameterError(f"{where}: unknown key(s) {unknown}; known: {sorted(_FILE_KEYS)}")
    if not isinstance(doc.get("curve", ""), str):
        raise ParameterError(f"{where}: 'curve' must be the name of an S-N curve")
    try:
        curve = sn_curve(str(doc.get("curve", "D-cathodic")))
    except ValueError as err:
        raise ParameterError(f"{where}: {err}") from None
    states, names = [], set()
    for k, s in enumerate(raw, start=1):
        if not isinstance(s, dict):
            raise ParameterError(f"{where}: sea state {k} is not a mapping")
        bad = sorted(map(str, set(s) - _SEA_KEYS))
        if bad:
            raise ParameterError(f"{where}: sea state {k}: unknown key(s) {bad}")
        label = f"{where}: sea state {k}"
        if ("probability" in s) == ("hours_per_year" in s):
            raise ParameterError(f"{label}: give 'probability' or 'hours_per_year'")
        share = (number(s["probability"], f"{label}: probability", low=0.0, low_open=True,
                        high=1.0) if "probability" in s
                 else number(s["hours_per_year"], f"{label}: hours_per_year", low=0.0,
                             low_open=True, high=SECONDS_PER_YEAR / 3600.0)
                 * 3600.0 / SECONDS_PER_YEAR)
        if "significant_wave_height" not in s:
            raise ParameterError(f"{label}: needs significant_wave_height [m]")
        hs = number(s["significant_wave_height"], f"{label}: significant_wave_height [m]",
                    low=0.0)
        tp = s.get("peak_period")
        if tp is not None:
            tp = number(tp, f"{label}: peak_period [s]", low=0.0, low_open=True)
        name = s.get("name", f"Hs {hs:g} m" + (f", Tp {tp:g} s" if tp is not None else ""))
        if not isinstance(name, (str, int, float)) or isinstance(name, bool):
            raise ParameterError(f"{label}: name must be text")
        name = str(name)
        if len(name) > 64:
            raise ParameterError(f"{label}: name longer than 64 characters")
        if name in names:  # a set: linear in the number of states
            raise ParameterError(f"{label}: duplicate name {name!r} (each state's damage is "
                                 "keyed by its name; give every state its own)")
        names.add(name)
        sea = ({"spectrum": "pierson_moskowitz"} if tp is None else
               {"spectrum": "jonswap", "peak_period": tp,
                "peak_enhancement": number(doc.get("peak_enhancement", 3.3),
                                           f"{where}: peak_enhancement", low=1.0, high=7.0)})
        states.append({"name": name, "significant_wave_height": hs,
                       "peak_period": tp, "share_of_year": share,
                       "sea": {"significant_wave_height": hs, **sea}})
    total = sum(s["share_of_year"] for s in states)
    if total > 1.0 + 1e-9:
        raise ParameterError(f"{where}: the sea states add up to {total:.6g} of a year (> 1)")
    duration = number(doc.get("duration", 3600.0), f"{where}: duration [s]", low=0.0,
                      low_open=True, high=30 * 86400.0)
    seeds = number(doc.get("seeds", 1), f"{where}: seeds", low=1, high=MAX_SEEDS, integer=True)
    return {"curve": curve.name, "curve_key": str(doc.get("curve", "D-cathodic")),
            "stress_concentration_factor": number(
                doc.get("stress_concentration_factor", 1.0),
                f"{where}: stress_concentration_factor", low=1.0, high=10.0),
            "design_fatigue_factor": number(doc.get("design_fatigue_factor", 1.0),
                                            f"{where}: design_fatigue_factor", low=1.0,
                                            high=100.0),
            "duration": duration, "seeds": seeds, "sea_states": states,
            "share_of_year": total}


def combine_damage(per_state: list[np.ndarray], shares: list[float], durations: list[float],
                   design_fatigue_factor: float) -> dict[str, Any]:
    """Annual damage per section, sum_i f_i (T_year / T_i) D_i, and the lives it implies."""
    annual = [np.asarray(d) * f * SECONDS_PER_YEAR / t
              for d, f, t in zip(per_state, shares, durations)]
    total = np.sum(annual, axis=0)
    k = int(np.argmax(total))
    life = math.inf if total[k] <= 0 else 1.0 / total[k]
    return {"section": k, "annual_damage_per_section": total.tolist(),
            "annual_damage_per_state": [float(a[k]) for a in annual],
            "fatigue_life_years": life, "design_life_years": life / design_fatigue_factor}


def _fatigue_settings(scatter: dict[str, Any]) -> dict[str, Any]:
    """The scatter file's S-N settings by their parameter names."""
    return {"sn_curve": scatter["curve_key"],
            "stress_concentration_factor": scatter["stress_concentration_factor"],
            "design_fatigue_factor": scatter["design_fatigue_factor"]}


def _state_label(state: dict[str, Any], case: str = "") -> str:
    """A run's label: the sea state's name, and the case's where there are several."""
    return f"{state['name']} [{case}]" if case else state["name"]


def _sea_tasks(scatter: dict[str, Any], changes: dict[str, Any], case: str = "",
               **task: Any) -> list[dict[str, Any]]:
    """A task for every seed of every sea state: ``changes``, the S-N settings and the sea."""
    return [make_task(duration=scatter["duration"], seed=seed, label=_state_label(s, case),
                      changes={**changes, **_fatigue_settings(scatter), **s["sea"]}, **task)
            for s in scatter["sea_states"] for seed in range(1, scatter["seeds"] + 1)]


def _check_states(scatter: dict[str, Any], params: TetherParameters) -> None:
    """Refuse a bad Tp, gamma, or a sea that breaks in this water, before anything runs."""
    for k, s in enumerate(scatter["sea_states"], start=1):
        try:
            params.replace(**s["sea"])
        except ParameterError as err:
            raise ParameterError(f"sea state {k} ({s['name']}): {err}") from None


class DivergedStateError(RuntimeError):
    """A sea state's run diverged: the diagram has no fatigue life to give."""


def _state_runs(results: list[dict[str, Any]], scatter: dict[str, Any],
                case: str = "") -> list[list[dict[str, Any]]]:
    """Each sea state's runs (its seeds); :class:`DivergedStateError` naming the first that
    diverged."""
    out = []
    for s in scatter["sea_states"]:
        label = _state_label(s, case)
        runs = [r for r in results if r["label"] == label]
        bad = [r for r in runs if r["status"] != "ok"]
        if bad:
            raise DivergedStateError(f"sea state {label} diverged: {bad[0]['status']}")
        out.append(runs)
    return out


def _combine(scatter: dict[str, Any], per_state: list[np.ndarray], durations: list[float],
             x: np.ndarray) -> dict[str, Any]:
    """:func:`combine_damage` of the seeds' mean damage per state, with the worst section's
    height and each state's row (its run's damage there, its annual damage and share)."""
    combined = combine_damage(per_state, [s["share_of_year"] for s in scatter["sea_states"]],
                              durations, scatter["design_fatigue_factor"])
    k = combined["section"]
    total = sum(combined["annual_damage_per_state"])
    rows = [{**s, "damage_in_run_at_worst_section": float(d[k]), "annual_damage": a,
             "share_of_damage": a / total if total > 0 else 0.0}
            for s, d, a in zip(scatter["sea_states"], per_state,
                               combined["annual_damage_per_state"])]
    return {**combined, "section_x_m": float(x[k]), "annual_damage": total, "sea_states": rows}


def _common(scatter: dict[str, Any]) -> dict[str, Any]:
    """The result's keys shared by a tendon's and a layout's assessment."""
    return {"curve": scatter["curve"],
            "stress_concentration_factor": scatter["stress_concentration_factor"],
            "design_fatigue_factor": scatter["design_fatigue_factor"],
            "spectrum": "JONSWAP (DNV-RP-C205 3.5.5) of each Hs and Tp; Pierson-Moskowitz of Hs "
                        "where no Tp is given",
            "duration_per_state_s": scatter["duration"], "seeds": scatter["seeds"],
            "share_of_year_covered": scatter["share_of_year"]}


def fatigue(scatter: dict[str, Any], params: TetherParameters, *, preset: str,
            config: str | None, changes: dict[str, Any], workers: int | None = None,
            dask_address: str | None = None, progress: bool = False) -> dict[str, Any]:
    """Run every sea state of ``scatter`` (seeds averaged) and combine the damage."""
    params = params.replace(**_fatigue_settings(scatter))  # validates the file's values
    _check_states(scatter, params)
    check_run_count(len(scatter["sea_states"]) * scatter["seeds"])
    tasks = _sea_tasks(scatter, changes, preset=preset, config=config, fatigue=True)
    check_tasks(tasks, workers=workers)
    results = run_tasks(tasks, workers=workers, dask_address=dask_address, progress=progress,
                        desc="fatigue")
    runs = _state_runs(results, scatter)
    x = Beam.from_parameters(params).x
    c = _combine(scatter, [np.mean([r["damage_per_section"] for r in rr], axis=0) for rr in runs],
                 [rr[0]["simulated_duration"] for rr in runs], x)
    return {**_common(scatter), "thickness_m": params.wall_thickness,
            "section_x_m": c["section_x_m"], "x_m": x.tolist(),
            "fatigue_life_years": c["fatigue_life_years"],
            "design_life_years": c["design_life_years"],
            "annual_damage_per_section": c["annual_damage_per_section"],
            "sea_states": c["sea_states"]}


#: The cases of a layout's assessment: the run without and with the sum-frequency loads.
CASES = {False: "first_order", True: "second_order"}
#: ``--second-order`` of ``assess fatigue --layout``: the cases it runs.
SECOND_ORDER_CHOICES = {"off": (False,), "on": (True,), "both": (False, True)}


def layout_cases(layout_path: str, changes: dict[str, Any], hydrodynamics: str | None,
                 second_order: str | None) -> tuple["Layout", tuple[bool, ...]]:
    """The layout as it will run (its base with ``changes``) and the second-order cases of
    ``second_order`` (``on``, ``off``, ``both``; None: the file's ``second_order_loads``);
    ParameterError where the sum-frequency loads are asked of a hull that has none (they are
    the panel data's, on a coupled platform)."""
    from .model.layout import Layout

    layout = Layout.load(layout_path, changes, hydrodynamics=hydrodynamics)
    if second_order is None:
        cases = (layout.second_order_loads,)
    elif second_order in SECOND_ORDER_CHOICES:
        cases = SECOND_ORDER_CHOICES[second_order]
    else:
        raise ParameterError(f"--second-order = {second_order!r}; allowed: "
                             + ", ".join(SECOND_ORDER_CHOICES))
    if True in cases and (layout.hydrodynamics is None or not layout.coupled):
        raise ParameterError(
            f"--second-order {second_order or 'from the file'}: layout {layout_path!r} has "
            f"{'no panel data' if layout.coupled else 'a prescribed platform'}; the "
            "sum-frequency loads are those of a coupled hull on panel data (--hydrodynamics "
            "FILE, or the layout's hydrodynamics key)")
    return layout, cases


def layout_fatigue(scatter: dict[str, Any], layout_path: str, *, changes: dict[str, Any],
                   hydrodynamics: str | None = None, second_order: str | None = None,
                   workers: int | None = None, dask_address: str | None = None,
                   progress: bool = False) -> dict[str, Any]:
    """Every tendon's fatigue over ``scatter``: each sea state (seeds averaged) run on the
    whole layout of ``layout_path`` (:func:`~.sweep.run_layout_task`), once per case of
    ``second_order`` (:func:`layout_cases`), the damage of each tendon combined as a single
    tendon's (:func:`combine_damage`); with both cases, each tendon's ratio of the annual
    damage with the sum-frequency loads to that without (each at its most damaged section:
    the ratio of the lives, inverted).

    Parameters
    ----------
    scatter : dict
        :func:`read_scatter`'s diagram (its S-N settings go to every tendon's parameters).
    layout_path : str
        The layout file (a path or a file in the config folder).
    changes : dict
        Parameters of the layout's base by name (``--set``, ``--nodes``).
    hydrodynamics : str, optional
        The coupled hull's panel data, or ``"none"`` (None: the file's).
    second_order : str, optional
        ``"on"``, ``"off"`` or ``"both"`` (None: the file's ``second_order_loads``).
    workers, dask_address, progress
        As :func:`~.sweep.run_tasks`.

    Returns
    -------
    dict
        The diagram's settings, ``cases`` (``first_order``, ``second_order``), the
        ``governing_tendon`` of each case and ``tendons``: per tendon its ``name``, ``x_m``,
        ``y_m``, per case :func:`combine_damage`'s values with ``section_x_m``,
        ``annual_damage`` [1/yr] at that section and ``sea_states`` rows, and with both cases
        ``damage_ratio`` [-].
    """
    changes = {**changes, **_fatigue_settings(scatter)}
    layout, cases = layout_cases(layout_path, changes, hydrodynamics, second_order)
    _check_states(scatter, layout.base)
    check_run_count(len(scatter["sea_states"]) * scatter["seeds"] * len(cases))
    names = {CASES[c]: c for c in cases}
    tasks = [t for name, c in names.items()
             for t in _sea_tasks(scatter, changes, name, preset="", layout=str(layout_path),
                                 hydrodynamics=hydrodynamics, second_order=c)]
    results = run_tasks(tasks, workers=workers, dask_address=dask_address, progress=progress,
                        desc="fatigue")
    tendons = [{"name": t.name, "x_m": t.x, "y_m": t.y} for t in layout.tendons]
    for name in names:
        runs = _state_runs(results, scatter, name)
        durations = [rr[0]["simulated_duration"] for rr in runs]
        for row, t in zip(tendons, layout.tendons):
            per_state = [np.mean([r["damage_per_section"][t.name] for r in rr], axis=0)
                         for rr in runs]
            row[name] = _combine(scatter, per_state, durations,
                                 Beam.from_parameters(t.params).x)
    if len(names) == 2:
        for row in tendons:
            first, second = (row[CASES[c]]["annual_damage_per_section"] for c in (False, True))
            row["damage_ratio"] = (max(second) / max(first) if max(first) > 0 else math.nan)
    governing = {name: min(tendons, key=lambda r: r[name]["fatigue_life_years"])["name"]
                 for name in names}
    return {**_common(scatter), "layout": str(layout_path), "layout_name": layout.name,
            "platform": layout.platform,
            "hydrodynamics": None if layout.hydrodynamics is None else str(layout.hydrodynamics),
            "cases": list(names), "governing_tendon": governing, "tendons": tendons}


def plot_fatigue(result: dict[str, Any], path: Path) -> Path:
    """Annual damage per sea state at the worst section, and along the tendon (PNG)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.5))
    names = [s["name"] for s in result["sea_states"]]
    a.bar(range(len(names)), [s["annual_damage"] for s in result["sea_states"]])
    a.set_xticks(range(len(names)), names, rotation=30, ha="right", fontsize=8)
    a.set_ylabel("annual Miner damage at the worst section [1/yr]")
    a.set_title(f"x = {result['section_x_m']:.4g} m: life {result['fatigue_life_years']:.3g} yr, "
                f"design life {result['design_life_years']:.3g} yr", fontsize=9)
    b.semilogy(result["x_m"], np.maximum(result["annual_damage_per_section"], 1e-300), "o-")
    b.set_xlabel("height above the anchor x [m]")
    b.set_ylabel("annual damage [1/yr]")
    b.set_title(result["curve"], fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_layout_fatigue(result: dict[str, Any], path: Path) -> Path:
    """Every tendon's annual damage at its most damaged section by case, and the governing
    tendon's per sea state (PNG)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4.5))
    cases, tendons = result["cases"], result["tendons"]
    width = 0.8 / len(cases)
    for i, case in enumerate(cases):
        a.bar(np.arange(len(tendons)) + (i - (len(cases) - 1) / 2) * width,
              [max(t[case]["annual_damage"], 1e-300) for t in tendons], width,
              label=case.replace("_", " "))
        worst = next(t for t in tendons if t["name"] == result["governing_tendon"][case])
        states = worst[case]["sea_states"]
        b.bar(np.arange(len(states)) + (i - (len(cases) - 1) / 2) * width,
              [max(s["annual_damage"], 1e-300) for s in states], width,
              label=f"{case.replace('_', ' ')}: {worst['name']}, life "
                    f"{worst[case]['fatigue_life_years']:.3g} yr")
    a.set_yscale("log")
    a.set_xticks(range(len(tendons)), [t["name"] for t in tendons], rotation=30, ha="right",
                 fontsize=8)
    a.set_ylabel("annual Miner damage at the most damaged section [1/yr]")
    a.set_title(f"{result['layout_name']}: {result['curve']}", fontsize=9)
    a.legend(fontsize=8)
    b.set_yscale("log")
    names = [s["name"] for s in states]
    b.set_xticks(range(len(names)), names, rotation=30, ha="right", fontsize=8)
    b.set_ylabel("annual damage of the governing tendon [1/yr]")
    b.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
