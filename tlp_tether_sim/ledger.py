"""The paper audited claim by claim: every quantitative statement and stated trend of
Gadagi & Benaroya (2006) with ours beside it, a verdict and the reason.

``study all`` runs every study, then :func:`build_ledger` reads their outputs and writes
``ledger.md`` and ``ledger.csv``. Each claim is a function of the studies' outputs, so the
verdicts and the numbers in the reasons are recomputed with every run: nothing here is a
stored result.

Verdicts
--------
reproduced
    A value: the paper's value lies within our range over seeds, widened by
    :data:`VALUE_TOLERANCE` on each side. A trend: our means show it.
not reproduced
    Ours differ, and no arithmetic or physical argument rules the paper's value out.
not reproducible
    The paper's value contradicts the paper's own data or a bound of the physics (a stress
    below the static axial stress of the stated tension, a frequency below every frequency the
    tether and the sea have, two of its own numbers that cannot both hold).
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

import numpy as np

from .model import TONNE_FORCE, load_preset

REPRODUCED, NOT_REPRODUCED, NOT_REPRODUCIBLE = "reproduced", "not reproduced", "not reproducible"
VERDICTS = (REPRODUCED, NOT_REPRODUCED, NOT_REPRODUCIBLE)
#: A value is reproduced when the paper's lies within [min, max] over seeds widened by this [-].
VALUE_TOLERANCE = 0.10
#: The paper's "in 2000 s" counts, and the duration of its tether runs [s].
PAPER_DURATION = 2000.0
#: A response "grows with time" when its max over the last quarter is this times the first's.
GROWTH_RATIO = 1.5
#: A high-frequency oscillation is "superimposed" when it holds this share of the variance.
VISIBLE_SHARE = 0.01
MPA = 1e6
T1562, T3125, T4687 = "T=1562.5t", "T=3125t", "T=4687.5t"


@dataclass
class Row:
    """One claim of the paper and our verdict on it."""

    key: str
    where: str
    statement: str
    paper: str
    ours: str
    verdict: str
    reason: str


class Evidence:
    """Read access to the outputs of :func:`tlp_tether_sim.studies.run_study`, by study name."""

    def __init__(self, outputs: dict[str, dict[str, Any]]) -> None:
        self.outputs = outputs

    def stat(self, study: str, case: str, metric: str) -> dict[str, float]:
        return self.outputs[study]["aggregate"][case][metric]

    def mean(self, study: str, case: str, metric: str) -> float:
        return float(self.stat(study, case, metric)["mean"])

    def text(self, study: str, case: str, metric: str, scale: float = 1.0, unit: str = "",
             digits: int = 4) -> str:
        """``mean +- std (min..max) unit`` over seeds."""
        s = self.stat(study, case, metric)
        seeds = self.outputs[study]["aggregate"][case]["seeds"]
        return (f"{s['mean'] / scale:.{digits}g} +- {s['std'] / scale:.2g} "
                f"({s['min'] / scale:.{digits}g}..{s['max'] / scale:.{digits}g}; {seeds} seeds)"
                + (f" {unit}" if unit else ""))

    def within(self, study: str, case: str, metric: str, paper: float) -> bool:
        s = self.stat(study, case, metric)
        lo, hi = sorted((s["min"] * (1 - VALUE_TOLERANCE), s["max"] * (1 + VALUE_TOLERANCE)))
        return bool(lo <= paper <= hi)

    def modes(self, study: str, case: str) -> dict[str, np.ndarray]:
        return self.outputs[study]["modes"][case]

    def trend(self, study: str, index: int) -> tuple[str, bool, str]:
        return self.outputs[study]["trends"][index]

    def params(self, study: str, case: str):
        return _case_params(study, case)

    def duration(self, study: str) -> float:
        return float(self.outputs[study]["duration"])

    def spectrum_peak(self, study: str, case: str, key: str, band: tuple[float, float]) -> float:
        """Frequency of the highest PSD value of seed 1 within ``band`` [Hz]."""
        r = next(r for r in self.outputs[study]["results"]
                 if r["label"] == case and "psd" in r)
        f, p = r["psd"]["frequency"], r["psd"][key]
        sel = (f >= band[0]) & (f <= band[1])
        return float(f[sel][np.argmax(p[sel])]) if sel.any() else math.nan


Claim = tuple[str, str, str, Callable[[Evidence], tuple[str, str, str, str]]]


def _verdict(ok: bool, reason_if_not: Callable[[], tuple[str, str]],
             reason_if_ok: str = "") -> tuple[str, str]:
    return (REPRODUCED, reason_if_ok) if ok else reason_if_not()


def _value(study: str, case: str, metric: str, paper: float, scale: float, unit: str,
           explain: Callable[[Evidence], tuple[str, str]] | None = None):
    """A claim of one value: reproduced when the paper's lies within our seeds' range."""
    def evaluate(ev: Evidence):
        ours = ev.text(study, case, metric, scale, unit)
        if ev.within(study, case, metric, paper * scale):
            return (f"{paper:g} {unit}", ours, REPRODUCED,
                    f"within our range over seeds (+-{100 * VALUE_TOLERANCE:g} %)")
        ratio = ev.mean(study, case, metric) / (paper * scale) if paper else math.inf
        verdict, reason = (explain(ev) if explain else
                           (NOT_REPRODUCED, "no physical or arithmetic reason found"))
        return f"{paper:g} {unit}", ours, verdict, f"ours / paper = {ratio:.3g}; {reason}"
    return evaluate


# ---- the reasons that can be computed ----------------------------------------------------------
def _static_axial(tension_t: float) -> Callable[[Evidence], tuple[str, str]]:
    """A tether stress below T/A cannot be carried by this section under that tension."""
    def explain(ev: Evidence) -> tuple[str, str]:
        p = load_preset("tether")
        floor = tension_t * TONNE_FORCE / p.area / MPA
        return (NOT_REPRODUCIBLE,
                f"below the static axial stress T/A = {floor:.4g} MPa that the section of "
                f"Table 5 (A = {p.area:.4g} m^2) carries under {tension_t:g} t before any wave "
                "acts") if floor > 0 else (NOT_REPRODUCED, "no reason found")
    return explain


def _paper_stress(tension_t: float, paper: float) -> Callable[[Evidence], tuple[str, str]]:
    def explain(ev: Evidence) -> tuple[str, str]:
        p = load_preset("tether")
        if paper * MPA < tension_t * TONNE_FORCE / p.area:
            return _static_axial(tension_t)(ev)
        return NOT_REPRODUCED, "no physical or arithmetic reason found"
    return explain


def _lab_k(ev: Evidence) -> tuple[str, str]:
    from .studies import k_matches

    ks = k_matches(ev.outputs["lab_base_spring"])
    names = {"max_total_stress": "the max stress", "max_abs_axial_displacement": "max |u|",
             "max_abs_transverse_displacement": "max |v|"}
    parts = [f"{names[m]} needs K = {k:.3g} N m/rad" if k is not None else
             f"no K in 3.4..inf gives {names[m]}" for m, k in ks.items()]
    return (NOT_REPRODUCED, "the paper does not give the lab beam's K; at zero tension "
            + ", ".join(parts) + " (study `lab_base_spring`): no single K gives all three")


def _lab_unknown(ev: Evidence) -> tuple[str, str]:
    return (NOT_REPRODUCED, "the lab beam's K and M_p are not in the paper; no K reproduces its "
            "zero-tension row (study `lab_base_spring`), so no row is expected to match")


def _cycles_bound(study: str, case: str, cycles: float) -> Callable[[Evidence], tuple[str, str]]:
    """A transverse cycle count far below every frequency the tether and the sea have."""
    def explain(ev: Evidence) -> tuple[str, str]:
        from .model.waves import sea_peak_frequency

        f = cycles / PAPER_DURATION
        f_sea = sea_peak_frequency(ev.params(study, case))
        f1 = float(ev.modes(study, case)["transverse_hz"][0])
        text = (f"{cycles:g} cycles in {PAPER_DURATION:g} s is {f:.3g} Hz; the sea's spectral "
                f"peak is {f_sea:.3g} Hz ({f_sea * PAPER_DURATION:.0f} cycles) and the first "
                f"transverse mode {f1:.3g} Hz ({f1 * PAPER_DURATION:.0f} cycles)")
        if f < 0.5 * min(f_sea, f1):
            return NOT_REPRODUCIBLE, text + ": no response of this tether in this sea is so slow"
        return NOT_REPRODUCED, text
    return explain


def _tip_mass_for(frequency: float) -> float:
    """Tip mass giving the tether a first axial frequency ``frequency`` at 1562.5 t [kg]."""
    from scipy.optimize import brentq

    from .model import Beam, natural_frequencies

    def f(m: float) -> float:
        p = load_preset("tether", tip_mass=m)
        return natural_frequencies(Beam.from_parameters(p), p.tension).axial_hz[0] - frequency

    return float(brentq(f, 0.0, 1e8, xtol=1.0))


def _axial_cycles(ev: Evidence) -> tuple[str, str]:
    m = _tip_mass_for(1578.0 / PAPER_DURATION)
    return (NOT_REPRODUCIBLE,
            f"1578 cycles in {PAPER_DURATION:g} s is {1578 / PAPER_DURATION:.3g} Hz, against the "
            f"paper's own axial peak at 3.95 Hz ({3.95 * PAPER_DURATION:.0f} cycles); "
            f"{1578 / PAPER_DURATION:.3g} Hz would need a tip mass of {m / 1e3:.0f} t")


# ---- the claims --------------------------------------------------------------------------------
def _trend(study: str, index: int, explain: Callable[[Evidence], str] | None = None):
    """A trend checked by the study (its text and evidence are in the study's summary)."""
    def evaluate(ev: Evidence):
        text, ok, evidence = ev.trend(study, index)
        if ok:
            return "trend", evidence, REPRODUCED, ""
        return ("trend", evidence, NOT_REPRODUCED,
                explain(ev) if explain else "no physical reason found")
    return evaluate


def _check(paper: str, ours: Callable[[Evidence], tuple[bool, str]],
           why_not: Callable[[Evidence], tuple[str, str]] | str = "no physical reason found"):
    def evaluate(ev: Evidence):
        ok, text = ours(ev)
        if ok:
            return paper, text, REPRODUCED, ""
        verdict, reason = why_not(ev) if callable(why_not) else (NOT_REPRODUCED, why_not)
        return paper, text, verdict, reason
    return evaluate


def _pm_peak(ev: Evidence):
    from .model.waves import pm_peak_frequency

    w = pm_peak_frequency(0.3957, 9.81)
    return abs(w - 2.0) < 0.01 * 2.0, f"omega_peak = {w:.4f} rad/s for Hs = 0.3957 m"


def _section(paper: float, scale: float, unit: str, attr: str):
    def ours(ev: Evidence):
        value = getattr(load_preset("tether"), attr) / scale
        return abs(value / paper - 1) < 0.005, f"{value:.4g} {unit} from D, t and steel"
    return _check(f"{paper:g} {unit}", ours)


def _pretension(ev: Evidence):
    return 25000.0 / 16 == 1562.5, "25 000 t / 16 = 1562.5 t (the preset's tension)"


def _fourteen_nodes(ev: Evidence):
    from .convergence import mesh_errors

    worst = max(float(np.nanmax(np.abs(mesh_errors(p, 14)))) for p in ("tether", "lab_beam"))
    return worst < 1e-3, (f"at N = 14 the first three transverse frequencies are up to "
                          f"{100 * worst:.2f} % off the converged values (`convergence.md`)")


def _fourteen_why(ev: Evidence) -> tuple[str, str]:
    return (NOT_REPRODUCED, "second-order differences need N = 120 for 0.1 % on f1..f3 at "
            "every boundary condition; the studies here run at N = 120")


def _compare(study: str, a: str, b: str, metric: str, relation: str, words: str):
    """Our means of ``metric`` in cases ``a`` and ``b`` and whether ``a relation b`` holds."""
    def ours(ev: Evidence):
        x, y = ev.mean(study, a, metric), ev.mean(study, b, metric)
        ok = {"<": x < y, ">": x > y}[relation]
        return ok, f"{words}: {a} {x:.4g}, {b} {y:.4g}"
    return ours


def _all(*checks: Callable[[Evidence], tuple[bool, str]]):
    """All of ``checks`` hold; their evidence joined."""
    def ours(ev: Evidence):
        results = [check(ev) for check in checks]
        return all(ok for ok, _ in results), "; ".join(text for _, text in results)
    return ours


def _ratio(study: str, a: str, b: str, metric: str, low: float, high: float, words: str):
    def ours(ev: Evidence):
        r = ev.mean(study, b, metric) / ev.mean(study, a, metric)
        return low <= r <= high, f"{words}: {b} / {a} = {r:.3g} (accepted {low:g}..{high:g})"
    return ours


def _growth(ev: Evidence):
    g0 = ev.text("tether_tension", "T=0t", "transverse_growth", digits=3)
    return (ev.mean("tether_tension", "T=0t", "transverse_growth") > GROWTH_RATIO,
            f"max |v| last quarter / first quarter at 0 t: {g0} (growth: > {GROWTH_RATIO:g})")


def _buoyant(ev: Evidence) -> tuple[str, str]:
    p = load_preset("tether")
    w = (p.fluid_density * p.displaced_area - p.density * p.area) * p.gravity
    return (NOT_REPRODUCED,
            f"the tether of Table 5 is buoyant: net buoyancy {w:.0f} N/m, so at zero end "
            f"tension it still carries up to {w * p.submerged_length / 1e3:.0f} kN of effective "
            "tension and a stable static state; a growth needs a slack or compressed tether")


def _negative_u_at_zero(ev: Evidence):
    u = ev.mean("tether_tension", "T=0t", "mean_axial_displacement")
    return u < 0, f"mean u(L) at 0 t = {u:.3g} m"


def _stabilises(ev: Evidence):
    g0 = ev.mean("tether_tension", "T=0t", "transverse_growth")
    g1 = ev.mean("tether_tension", T1562, "transverse_growth")
    return g0 > GROWTH_RATIO >= g1, f"growth ratio 0 t: {g0:.3g}, 1562.5 t: {g1:.3g}"


def _below_yield(ev: Evidence):
    p = load_preset("tether")
    worst = max(ev.stat("tether_tension", c, "max_total_stress")["max"]
                for c in ("T=0t", T1562, T3125, T4687))
    return worst < p.yield_stress, (f"largest max stress over the Table 7 cases "
                                    f"{worst / MPA:.4g} MPa; yield {p.yield_stress / MPA:g} MPa")


def _total_falls_why(ev: Evidence) -> tuple[str, str]:
    p = load_preset("tether")
    floor = 1562.5 * TONNE_FORCE / p.area
    ours0 = ev.mean("tether_tension", "T=0t", "max_total_stress")
    verdict = NOT_REPRODUCIBLE if 136.68 * MPA < floor else NOT_REPRODUCED
    return (verdict, f"the total stress at 1562.5 t is at least T/A = {floor / MPA:.4g} MPa, "
            f"above the paper's own 136.68 MPa at 0 t (ours at 0 t: {ours0 / MPA:.4g} MPa): "
            "with this section it cannot fall from 0 to 1562.5 t")


def _yield_why(ev: Evidence) -> tuple[str, str]:
    p = load_preset("tether")
    floor = 4687.5 * TONNE_FORCE / p.area
    return (NOT_REPRODUCIBLE, f"at 4687.5 t the static axial stress alone, T/A = "
            f"{floor / MPA:.4g} MPa, exceeds the yield stress {p.yield_stress / MPA:g} MPa")


def _well_below_yield(ev: Evidence):
    p = load_preset("tether")
    worst = max(ev.stat("tether_hs", c, "max_total_stress")["max"]
                for c in ("Hs=9m", "Hs=12m", "Hs=15m", "Hs=20m"))
    return worst < 0.8 * p.yield_stress, (f"largest max stress over Hs = 9..20 m at 1562.5 t "
                                          f"{worst / MPA:.4g} MPa ({worst / p.yield_stress:.2f} "
                                          "of yield)")


def _static_share(ev: Evidence):
    shares = [ev.mean("tether_hs", c, "mean_axial_displacement")
              / ev.mean("tether_hs", c, "max_abs_axial_displacement")
              for c in ("Hs=9m", "Hs=12m", "Hs=15m", "Hs=20m")]
    return min(shares) > 0.5, ("mean u(L) / max |u(L)| over Hs = 9..20 m: "
                               + ", ".join(f"{s:.2f}" for s in shares))


def _axial_peak(study: str, case: str, paper: float):
    def ours(ev: Evidence):
        f_ax = float(ev.modes(study, case)["axial_hz"][0])
        f_psd = ev.spectrum_peak(study, case, "axial", (0.5 * paper, 2.0 * paper))
        ok = abs(f_psd / paper - 1) < VALUE_TOLERANCE
        return ok, (f"first axial mode {f_ax:.4g} Hz (the preset's tip mass is chosen from this "
                    f"claim); PSD peak of u(L) between {0.5 * paper:g} and {2 * paper:g} Hz: "
                    f"{f_psd:.4g} Hz")
    return ours


def _transverse_peak(ev: Evidence):
    f = ev.mean("tether_hs", "Hs=9m", "transverse_peak_frequency")
    return abs(f / 0.0366 - 1) < VALUE_TOLERANCE, f"transverse PSD peak at Hs = 9 m: {f:.4g} Hz"


def _transverse_peak_why(ev: Evidence) -> tuple[str, str]:
    from .model.waves import sea_peak_frequency

    f_sea = sea_peak_frequency(ev.params("tether_hs", "Hs=9m"))
    f1 = float(ev.modes("tether_hs", "Hs=9m")["transverse_hz"][0])
    verdict = NOT_REPRODUCIBLE if 0.0366 < 0.75 * min(f_sea, f1) else NOT_REPRODUCED
    return verdict, (f"0.0366 Hz is below both the sea's peak ({f_sea:.4g} Hz at Hs = 9 m) and "
                     f"the first transverse mode ({f1:.4g} Hz), where the response has no reason "
                     "to peak")


def _fundamentals(ev: Evidence):
    fa = float(ev.modes("tether_hs", "Hs=9m")["axial_hz"][0])
    ft = float(ev.modes("tether_hs", "Hs=9m")["transverse_hz"][0])
    ok = abs(fa / 3.95 - 1) < VALUE_TOLERANCE and abs(ft / 0.0366 - 1) < VALUE_TOLERANCE
    return ok, f"first axial mode {fa:.4g} Hz, first transverse mode {ft:.4g} Hz"


def _wave_forced(ev: Evidence) -> str:
    from .model.waves import sea_peak_frequency

    f_sea = sea_peak_frequency(ev.params("tether_tension", T1562))
    f1 = [float(ev.modes("tether_tension", c)["transverse_hz"][0]) for c in (T1562, T4687)]
    return (f"the highest transverse PSD peak is the wave-forced one at the sea's peak "
            f"({f_sea:.3g} Hz) in every case: the first mode ({f1[0]:.3g}..{f1[1]:.3g} Hz) lies "
            "above it and moves up with tension (the `modes_rise` row) without carrying the "
            "most energy")


def _consistent_4hz(ev: Evidence):
    peaks = {c: ev.spectrum_peak("tether_tension", c, "axial", (2.0, 8.0))
             for c in (T1562, T3125, T4687)}
    ok = all(abs(f / 4.0 - 1) < 0.15 for f in peaks.values())
    return ok, "PSD peak of u(L) in 2..8 Hz: " + ", ".join(f"{c} {f:.3g} Hz"
                                                         for c, f in peaks.items())


def _hf_superimposed(ev: Evidence):
    s = {c: ev.mean("lab_tension", c, "axial_high_frequency_share") for c in ("0B", "50B", "100B")}
    ok = s["50B"] > VISIBLE_SHARE and s["100B"] > VISIBLE_SHARE and s["100B"] > 10 * s["0B"]
    return ok, ("share of the variance of u(L) above 10x the sea's peak frequency: "
                + ", ".join(f"{c} {v:.2g}" for c, v in s.items()))


def _hf_why(ev: Evidence) -> tuple[str, str]:
    m = ev.modes("lab_tension", "100B")
    dt = ev.params("lab_tension", "100B").time_step
    return (NOT_REPRODUCED, f"at 100B the first transverse modes are "
            f"{', '.join(f'{f:.3g}' for f in m['transverse_hz'][:3])} Hz and the first axial "
            f"mode {m['axial_hz'][0]:.4g} Hz; under a constant tension and this sea none is "
            f"excited to 1 % of the variance of u(L) (the step, {dt:g} s, resolves up to "
            f"{0.5 / dt:g} Hz, so an axial ringing at {m['axial_hz'][0]:.4g} Hz could not show)")


def _lab_u_why(ev: Evidence) -> tuple[str, str]:
    from .studies import STUDIES

    labels = [c.label for c in STUDIES["lab_tension"]().cases]
    u = [ev.mean("lab_tension", c, "max_abs_axial_displacement") for c in labels]
    k = int(np.argmin(u))
    u0 = _static_stretch("lab_tension", "100B")
    return (NOT_REPRODUCED, f"max |u(L)| is lowest at {labels[k]} ({u[k]:.3g} m) and rises "
            f"again to {u[-1]:.3g} m at 100B, where the static stretch alone is {u0:.3g} m: "
            "above a few B the elongation, which grows with the tension, dominates")


def _lab_axial_frequency(ev: Evidence):
    f0 = ev.mean("lab_tension", "0B", "axial_peak_frequency")
    f1 = ev.mean("lab_tension", "100B", "axial_peak_frequency")
    res = ev.outputs["lab_tension"]["results"]
    df = next(float(r["psd"]["frequency"][1]) for r in res if "psd" in r)
    ok = (abs(f0 / 0.1464 - 1) < VALUE_TOLERANCE and abs(f1 / 0.1953 - 1) < VALUE_TOLERANCE)
    return ok, (f"PSD peak of u(L): 0B {f0:.3g} Hz, 100B {f1:.3g} Hz (Welch resolution "
                f"{df:.3g} Hz); first axial mode 0B "
                f"{float(ev.modes('lab_tension', '0B')['axial_hz'][0]):.4g} Hz")


def _lab_axial_why(ev: Evidence) -> tuple[str, str]:
    from .model.waves import sea_peak_frequency

    fa = float(ev.modes("lab_tension", "0B")["axial_hz"][0])
    f_sea = sea_peak_frequency(ev.params("lab_tension", "0B"))
    return (NOT_REPRODUCED, f"0.15-0.2 Hz is in the wave band (peak {f_sea:.3g} Hz), far below "
            f"the first axial mode ({fa:.4g} Hz): an axial response there is the geometric "
            "shortening that follows the transverse motion, and 60 s runs resolve its peak only "
            "to the Welch resolution")


def _static_stretch(study: str, case: str) -> float:
    """u(L) of the static state of a case [m]."""
    from .model import Beam, static_equilibrium

    p = _case_params(study, case)
    return float(static_equilibrium(Beam.from_parameters(p), p.tension)[2 * p.nodes - 2])


def _case_params(study: str, case: str):
    """The parameters a case of a study runs with."""
    from .studies import STUDIES, case_parameters

    s = STUDIES[study]()
    return case_parameters(s, next(c for c in s.cases if c.label == case))


def _below_stretch(study: str, case: str, paper: float) -> Callable[[Evidence], tuple[str, str]]:
    def explain(ev: Evidence) -> tuple[str, str]:
        u0 = _static_stretch(study, case)
        if paper < u0:
            return (NOT_REPRODUCIBLE, f"below the static stretch u(L) = {u0:.4g} m of the stated "
                    "tension (T L / EA with the weight and buoyancy along the tether): the axial "
                    "displacement's maximum cannot be smaller than its static part")
        return NOT_REPRODUCED, "no physical or arithmetic reason found"
    return explain


def _stretch_dominates(ev: Evidence) -> tuple[str, str]:
    u0 = _static_stretch("tether_tension", T1562)
    return (NOT_REPRODUCED, f"under 1562.5 t max |u(L)| is mostly the static stretch "
            f"({u0:.3g} m), which is absent at 0 t; the paper's own 0.0551 m at 1562.5 t is below "
            "that stretch (see the row of that value)")


def _lab_decrease(ev: Evidence):
    from .studies import STUDIES

    labels = [c.label for c in STUDIES["lab_tension"]().cases]
    u = [ev.mean("lab_tension", c, "max_abs_axial_displacement") for c in labels]
    v = [ev.mean("lab_tension", c, "max_abs_transverse_displacement") for c in labels]
    ok = bool(np.all(np.diff(u) < 0) and np.all(np.diff(v) < 0))
    return ok, (f"max |u| {u[0]:.3g} -> {u[-1]:.3g} m (falls at every step: "
                f"{bool(np.all(np.diff(u) < 0))}), max |v| {v[0]:.3g} -> {v[-1]:.3g} m "
                f"(at every step: {bool(np.all(np.diff(v) < 0))})")


def _lab_minimum(ev: Evidence):
    from .studies import STUDIES

    labels = [c.label for c in STUDIES["lab_tension"]().cases]
    s = [ev.mean("lab_tension", c, "max_total_stress") for c in labels]
    k = labels[int(np.argmin(s))]
    return k in ("25B", "30B"), f"lowest max stress at {k} ({min(s) / MPA:.3g} MPa)"


def _feedback_bound(ev: Evidence):
    metric = "max_abs_transverse_displacement"
    return (ev.stat("feedback", "feedback", metric)["max"] <= 0.6,
            "max |v(L)| with feedback: " + ev.text("feedback", "feedback", metric, unit="m"))


def _feedback_why(ev: Evidence) -> tuple[str, str]:
    metric = "max_abs_transverse_displacement"
    c, f = ev.mean("feedback", "constant", metric), ev.mean("feedback", "feedback", metric)
    return (NOT_REPRODUCED, f"the paper does not give its rule fully (ours: the study's note); "
            f"ours lowers max |v(L)| from {c:.3g} m (constant) by {100 * (1 - f / c):.0f} %, "
            "and its constant-tension response is larger than the paper's (rows v_1562, "
            "v_3125), so the paper's bound is not the one to expect")


def _harmonic_heave_why(ev: Evidence) -> str:
    fa = float(ev.modes("harmonic", "w=6")["axial_hz"][0])
    amp = [1 / abs(1 - (w / (2 * math.pi * fa)) ** 2) for w in (6, 9, 12, 15)]
    return (f"our first axial mode ({fa:.3g} Hz) lies above all four excitations "
            f"(0.95-2.39 Hz): the quasi-static amplification 1/|1 - (f/f_a)^2| rises with omega "
            "(" + ", ".join(f"{a:.2f}" for a in amp) + "). The heave can only fall with omega "
            "above the axial resonance, e.g. at the paper's 0.79 Hz of its 1578 cycles")


def _surge_unaffected(ev: Evidence):
    base = ev.mean("harmonic", "constant", "max_abs_transverse_displacement")
    worst = max(abs(ev.mean("harmonic", c, "max_abs_transverse_displacement") / base - 1)
                for c in ("w=6", "w=9", "w=12", "w=15"))
    return worst < VALUE_TOLERANCE, (f"max |v(L)| under harmonic tension differs from the "
                                     f"constant-tension case by up to {100 * worst:.1f} %")


def _surge_why(ev: Evidence) -> tuple[str, str]:
    from .studies import parametric_resonance

    base = ev.mean("harmonic", "constant", "max_bending_stress")
    parts = []
    for case, w in (("w=6", 6.0), ("w=9", 9.0), ("w=12", 12.0), ("w=15", 15.0)):
        n, _, d = parametric_resonance(w, ev.modes("harmonic", case)["transverse_hz"])
        ratio = ev.mean("harmonic", case, "max_bending_stress") / base
        parts.append(f"{case}: mode {n}, detuning {100 * d:+.1f} %, bending x {ratio:.3g}")
    return (NOT_REPRODUCED, "principal parametric resonance (omega near 2 omega_n; "
            "`harmonic/summary.md`) multiplies the bending stress against constant tension: "
            + "; ".join(parts))


def _ledger_claims() -> list[Claim]:
    from .studies import STUDIES

    claims: list[Claim] = [
        ("pm_peak", "sec. 4, Table 2", "omega_peak = 2 rad/s corresponds to Hs = 0.3957 m (PM)",
         _check("2 rad/s", _pm_peak)),
        ("fourteen_nodes", "sec. 4", "fourteen nodes are used (taken as converged)",
         _check("N = 14", _fourteen_nodes, _fourteen_why)),
    ]
    lab = STUDIES["lab_tension"]()
    names = {"max_total_stress": ("max stress", MPA, "MPa"),
             "max_abs_axial_displacement": ("max |u(L)|", 1.0, "m"),
             "max_abs_transverse_displacement": ("max |v(L)|", 1.0, "m")}
    for c in lab.cases:
        for metric, value in c.paper.items():
            what, scale, unit = names[metric]
            where = "Table 3" + ("; sec. 4 text (Fig. 4)" if c.label == "0B" else "")
            claims.append((f"table3_{c.label}_{metric}", where, f"lab beam {c.label}: {what}",
                           _value("lab_tension", c.label, metric, value, scale, unit,
                                  _lab_k if c.label == "0B" else _lab_unknown)))
    claims += [
        ("lab_both_decrease", "sec. 4", "both transverse and axial displacements decrease as "
         "the tension is increased", _check("trend", _lab_decrease, _lab_u_why)),
        ("lab_transverse_decrease", "sec. 4, Table 3", "transverse displacement decreases as "
         "the tension increases", _trend("lab_tension", 0)),
        ("lab_stress_minimum", "sec. 4, Table 3", "maximum stress falls, then rises again from "
         "about 30B (minimum 6.46 MPa at 25B)", _check("minimum at 25B", _lab_minimum)),
        ("lab_stress_falls_rises", "sec. 4", "maximum stress initially decreases with tension, "
         "then increases", _trend("lab_tension", 1)),
        ("lab_geometric_then_elongation", "sec. 4", "axial displacement geometric at no tension, "
         "elongation at high tension", _trend("lab_tension", 2)),
        ("lab_axial_frequency", "sec. 4", "frequency of axial vibration increases from 0.1464 "
         "to 0.1953 Hz from 0B to 100B", _check("0.1464 -> 0.1953 Hz", _lab_axial_frequency,
                                                  _lab_axial_why)),
        ("lab_high_frequency", "sec. 4, Figs 5-6", "at very large tensions (50B, 100B) a very "
         "high frequency oscillation is superimposed on the larger motion",
         _check("visible in Figs 5-6", _hf_superimposed, _hf_why)),
        ("pretension_share", "sec. 4.1, Table 5", "total pretension 25 000 t shared by 16 "
         "tethers: 1562.5 t each", _check("1562.5 t", _pretension)),
        ("section_ea", "Table 5", "EA = 1.92e7 kN",
         _section(1.92e7, 1e3, "kN", "axial_stiffness")),
        ("section_ei", "Table 5", "EI = 2.26e6 kN m^2",
         _section(2.26e6, 1e3, "kN m^2", "bending_stiffness")),
        ("section_mass", "Table 5", "mass 0.718 t/m",
         _section(0.718, 1e3, "t/m", "mass_per_length")),
        ("hs_transverse", "sec. 4.1, Fig. 7; conclusions", "increasing Hs increases the "
         "amplitude of the transverse response", _trend("tether_hs", 0)),
        ("hs_stress", "sec. 4.1, Table 6; conclusions", "the maximum stress increases with Hs",
         _trend("tether_hs", 2)),
    ]
    for c in STUDIES["tether_hs"]().cases:
        claims.append((f"table6_{c.label}", "Table 6", f"max stress at {c.label}, 1562.5 t",
                       _value("tether_hs", c.label, "max_total_stress",
                              c.paper["max_total_stress"], MPA, "MPa",
                              _paper_stress(1562.5, c.paper["max_total_stress"]))))
    claims += [
        ("hs_below_yield", "sec. 4.1 (after Table 5)", "the maximum stress is well below the "
         "yield stress", _check("well below 358 MPa", _well_below_yield)),
        ("hs_axial_constant", "sec. 4.1; conclusions", "the axial response does not increase "
         "substantially with Hs", _trend("tether_hs", 1)),
        ("hs_axial_from_tension", "sec. 4.1; conclusions", "a major portion of the axial "
         "displacement is caused by the end tension, a small one by the transverse motion",
         _check("mostly static stretch", _static_share)),
        ("psd_axial_395", "sec. 4.1, Fig. 8", "axial PSD peak at 3.95 Hz (Hs = 9 m)",
         _check("3.95 Hz", _axial_peak("tether_hs", "Hs=9m", 3.95))),
        ("psd_transverse_0366", "sec. 4.1, Fig. 9", "transverse PSD peak at 0.0366 Hz "
         "(Hs = 9 m)", _check("0.0366 Hz", _transverse_peak, _transverse_peak_why)),
        ("psd_fundamentals", "sec. 4.1", "the two peaks are the two fundamental frequencies "
         "(axial, transverse)", _check("3.95 Hz, 0.0366 Hz", _fundamentals,
                                       _transverse_peak_why)),
        ("zero_axial_negative", "sec. 4.1.1, Fig. 10; conclusions", "at zero end tension the "
         "axial displacement is geometric and negative", _check("u < 0", _negative_u_at_zero,
                                                                 _buoyant)),
        ("zero_growth", "sec. 4.1.1, Fig. 10; conclusions", "at zero end tension the transverse "
         "displacements (and the stress) increase with time", _check("grows", _growth,
                                                                      _buoyant)),
        ("tension_stabilises", "conclusions", "introducing an end tension stabilises the "
         "transverse response", _check("stationary under tension", _stabilises, _buoyant)),
    ]
    table7 = {"T=0t": (0.0, 132.82, 136.68), T1562: (1562.5, 45.49, 90.53),
              T3125: (3125.0, 31.69, 163.56), T4687: (4687.5, 31.10, 242.88)}
    for label, (t, bend, total) in table7.items():
        text = "; sec. 4.1.1 text" if t in (0.0, 1562.5) else ""
        claims += [
            (f"table7_{label}_bending", "Table 7" + text, f"max bending stress at {t:g} t",
             _value("tether_tension", label, "max_bending_stress", bend, MPA, "MPa")),
            (f"table7_{label}_total", "Table 7" + text, f"max total stress at {t:g} t",
             _value("tether_tension", label, "max_total_stress", total, MPA, "MPa",
                    _paper_stress(t, total))),
        ]
    claims += [
        ("more_cycles_under_tension", "sec. 4.1.1, Fig. 11", "more transverse cycles under "
         "1562.5 t than without tension",
         _check("more", _compare("tether_tension", T1562, "T=0t", "transverse_cycles", ">",
                                 "transverse cycles"))),
        ("axial_positive_1562", "sec. 4.1.1, Fig. 11", "under 1562.5 t the axial displacement "
         "is mainly positive (elongation)",
         _check("u > 0", lambda ev: (ev.mean("tether_tension", T1562, "mean_axial_displacement")
                                     > 0, "mean u(L) = " + ev.text("tether_tension", T1562,
                                                                   "mean_axial_displacement",
                                                                   unit="m")))),
        ("displacements_fall_1562", "sec. 4.1.1", "the absolute axial and transverse "
         "displacements decrease as the tension rises (0 -> 1562.5 t)",
         _check("both fall", _all(
             _compare("tether_tension", T1562, "T=0t", "max_abs_axial_displacement", "<",
                      "max |u|"),
             _compare("tether_tension", T1562, "T=0t", "max_abs_transverse_displacement", "<",
                      "max |v|")), _stretch_dominates)),
        ("v_1562", "sec. 4.1.1, Fig. 11", "max transverse displacement 0.8495 m at 1562.5 t",
         _value("tether_tension", T1562, "max_abs_transverse_displacement", 0.8495, 1.0, "m")),
        ("u_1562", "sec. 4.1.1, Fig. 11", "max axial displacement 0.0551 m at 1562.5 t",
         _value("tether_tension", T1562, "max_abs_axial_displacement", 0.0551, 1.0, "m",
                _below_stretch("tether_tension", T1562, 0.0551))),
        ("cycles_v_1562", "sec. 4.1.1", "about 16 transverse cycles in 2000 s at 1562.5 t",
         _value("tether_tension", T1562, "transverse_cycles", 16, 1.0, "",
                _cycles_bound("tether_tension", T1562, 16))),
        ("cycles_u_1562", "sec. 4.1.1", "about 1578 axial cycles in 2000 s at 1562.5 t",
         _value("tether_tension", T1562, "axial_cycles", 1578, 1.0, "", _axial_cycles)),
        ("v_3125", "sec. 4.1.1", "max transverse displacement reduced to 0.3884 m at 3125 t",
         _value("tether_tension", T3125, "max_abs_transverse_displacement", 0.3884, 1.0, "m")),
        ("u_doubles", "sec. 4.1.1", "the max axial displacement almost doubles when the "
         "tension doubles (1562.5 -> 3125 t)",
         _check("x 2", _ratio("tether_tension", T1562, T3125, "max_abs_axial_displacement",
                              1.6, 2.4, "max |u|"))),
        ("cycles_v_3125", "sec. 4.1.1", "transverse cycles in 2000 s rise to about 47 at "
         "3125 t", _value("tether_tension", T3125, "transverse_cycles", 47, 1.0, "",
                          _cycles_bound("tether_tension", T3125, 47))),
        ("cycles_u_same", "sec. 4.1.1", "axial cycles about the same at 3125 t as at 1562.5 t",
         _check("same", _ratio("tether_tension", T1562, T3125, "axial_cycles", 0.8, 1.25,
                               "axial cycles"))),
        ("stress_3125_text", "sec. 4.1.1 text (Table 7: 163.56)", "max stress increased to "
         "163.58 MPa at 3125 t", _value("tether_tension", T3125, "max_total_stress", 163.58, MPA,
                                        "MPa", _paper_stress(3125.0, 163.58))),
        ("below_yield_all", "sec. 4.1.1 (Table 7)", "in all cases the maximum total stress is "
         "below the yield stress, 358 MPa", _check("all below", _below_yield, _yield_why)),
        ("bending_falls", "sec. 4.1.1; conclusions", "bending stress falls with tension",
         _trend("tether_tension", 0)),
        ("total_falls_rises", "sec. 4.1.1; conclusions", "total stress falls, then rises with "
         "tension", _check("trend", lambda ev: ev.trend("tether_tension", 1)[1:],
                           _total_falls_why)),
        ("psd_axial_pair", "sec. 4.1.1, Figs 12-13; conclusions", "axial PSD peaks move to "
         "higher frequencies with tension (0 -> 1562.5 t)",
         _check("higher", _compare("tether_tension", T1562, "T=0t", "axial_peak_frequency", ">",
                                   "axial PSD peak [Hz]"))),
        ("psd_axial_4hz", "sec. 4.1.1, Figs 12-13", "a consistent axial peak at about 4 Hz "
         "under tension (the axial fundamental)", _check("about 4 Hz", _consistent_4hz)),
        ("psd_transverse_pair", "sec. 4.1.1, Figs 14-15; conclusions", "transverse PSD peaks "
         "move to higher frequencies with tension (0 -> 1562.5 t)",
         _check("higher", _compare("tether_tension", T1562, "T=0t", "transverse_peak_frequency",
                                   ">", "transverse PSD peak [Hz]"))),
        ("psd_transverse_all", "sec. 4.1.1 (over all Table 7 cases)", "transverse PSD peaks "
         "move up with tension from 1562.5 t", _trend("tether_tension", 2, _wave_forced)),
        ("modes_rise", "sec. 4.1.1", "higher tension, higher transverse natural frequencies",
         _trend("tether_tension", 3)),
        ("v_falls_from_zero", "sec. 4.1.1", "transverse displacement falls as the tension "
         "rises from zero", _trend("tether_tension", 4)),
        ("u_sign", "sec. 4.1.1; conclusions", "axial displacement negative at zero tension, "
         "positive under tension", _trend("tether_tension", 5,
                                          lambda ev: _buoyant(ev)[1])),
        ("abs_u_falls_rises", "conclusions", "the absolute max axial displacement first "
         "decreases (0 -> 1562.5 t), then increases with tension",
         _check("falls, rises", lambda ev: (
             _compare("tether_tension", T1562, "T=0t", "max_abs_axial_displacement", "<",
                      "")(ev)[0] and _compare("tether_tension", T3125, T1562,
                                              "max_abs_axial_displacement", ">", "")(ev)[0],
             "max |u|: " + ", ".join(
                 f"{c} {ev.mean('tether_tension', c, 'max_abs_axial_displacement'):.4g} m"
                 for c in ("T=0t", T1562, T3125, T4687))), _buoyant)),
        ("v_rises_at_high_tension", "conclusions", "at very high end tensions the transverse "
         "amplitude increases slightly (3125 -> 4687.5 t)",
         _check("rises", _compare("tether_tension", T4687, T3125,
                                  "max_abs_transverse_displacement", ">", "max |v|"))),
        ("feedback_bound", "sec. 4.1.2, Fig. 16", "with varying tension |v(L)| stays within "
         "+-0.6 m", _check("<= 0.6 m", _feedback_bound, _feedback_why)),
        ("feedback_lowers_v", "sec. 4.1.2; conclusions", "varying the tension lowers the max "
         "transverse displacement against constant tension", _trend("feedback", 0)),
        ("feedback_raises_u", "sec. 4.1.2; conclusions", "...at the price of a considerably "
         "larger axial displacement", _trend("feedback", 1)),
        ("harmonic_v_same", "sec. 4.1.3, Figs 18-19; conclusions", "the transverse response "
         "is about the same for all omega", _trend("harmonic", 0, lambda ev: _surge_why(ev)[1])),
        ("harmonic_axial_affected", "sec. 4.1.3; conclusions", "only the axial response is "
         "affected by the forcing frequency", _trend("harmonic", 1)),
        ("harmonic_heave_falls", "sec. 4.1.3", "increasing omega decreases the heave "
         "amplitude", _trend("harmonic", 2, _harmonic_heave_why)),
        ("harmonic_surge_unaffected", "conclusions", "the surge amplitude is not affected by "
         "the nonlinearity due to varying axial forces (same as under constant tension)",
         _check("unaffected", _surge_unaffected, _surge_why)),
    ]
    return claims


#: The keys of every claim, in the order of the ledger (a test holds the list).
def claim_keys() -> list[str]:
    return [key for key, *_ in _ledger_claims()]


def build_ledger(outputs: dict[str, dict[str, Any]]) -> list[Row]:
    """Every claim evaluated against the studies' ``outputs`` (name -> run_study output)."""
    ev = Evidence(outputs)
    rows = []
    for key, where, statement, evaluate in _ledger_claims():
        paper, ours, verdict, reason = evaluate(ev)
        rows.append(Row(key, where, statement, paper, ours, verdict, reason))
    return rows


def counts(rows: list[Row]) -> dict[str, int]:
    """Rows per verdict."""
    return {v: sum(r.verdict == v for r in rows) for v in VERDICTS}


def write_ledger(out: str | Path, rows: list[Row], *, seeds: int) -> tuple[Path, Path]:
    """``ledger.md`` and ``ledger.csv`` in ``out``."""
    out = Path(out)
    c = counts(rows)
    md = ["# The paper's claims, one by one", "",
          "Every quantitative statement and stated trend of Gadagi & Benaroya (2006) (tables, "
          "sec. 4, the figure discussions, the conclusions), our value (mean +- standard "
          f"deviation (min..max) over {seeds} seeds) and a verdict. Generated by "
          "`python -m tlp_tether_sim study all` from the studies in this folder; the verdict "
          "rules are in `tlp_tether_sim/ledger.py`.", "",
          f"**{len(rows)} claims: {c[REPRODUCED]} reproduced, {c[NOT_REPRODUCED]} not "
          f"reproduced, {c[NOT_REPRODUCIBLE]} not reproducible.**", "",
          "- *reproduced*: a value within our range over seeds widened by "
          f"+-{100 * VALUE_TOLERANCE:g} %, or a trend our means show;",
          "- *not reproduced*: ours differ, and nothing rules the paper's value out;",
          "- *not reproducible*: the paper's value contradicts its own data or a bound of the "
          "physics (the reason says which).", "",
          "| # | where | claim | paper | ours | verdict | reason |",
          "| --- | --- | --- | --- | --- | --- | --- |"]
    for i, r in enumerate(rows, 1):
        cells = [str(i), r.where, r.statement, r.paper, r.ours, f"**{r.verdict}**", r.reason]
        md.append("| " + " | ".join(x.replace("|", "\\|") for x in cells) + " |")
    md.append("")
    path_md = out / "ledger.md"
    path_md.write_text("\n".join(md))
    path_csv = out / "ledger.csv"
    with path_csv.open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["key", "where", "claim", "paper", "ours", "verdict", "reason"])
        for r in rows:
            w.writerow([r.key, r.where, r.statement, r.paper, r.ours, r.verdict, r.reason])
    return path_md, path_csv
