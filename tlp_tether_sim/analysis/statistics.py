"""Summary statistics of a recorded run: maxima, RMS, dominant frequencies, fatigue."""

from __future__ import annotations

from typing import Any

import numpy as np

from .fatigue import DNV_D_CATHODIC, miner_damage
from .records import Record
from .spectra import dominant_frequencies


def summarize(rec: Record, *, thickness: float = 0.03) -> dict[str, Any]:
    """Per signal: max |x|, RMS about the mean, mean, dominant frequencies [Hz]; and the Miner
    damage of the max-total-stress history (the envelope of the sections: conservative)."""
    out: dict[str, Any] = {}
    for name, s in rec.series.items():
        if len(s.values) < 8:
            continue
        x = s.values
        out[name] = {"unit": s.unit, "max_abs": float(np.max(np.abs(x))),
                     "mean": float(np.mean(x)),
                     "rms": float(np.sqrt(np.mean((x - x.mean()) ** 2))),
                     "dominant_frequencies_hz": dominant_frequencies(s.time, x)}
    if "max_total_stress" in rec:
        s = rec["max_total_stress"]
        res = miner_damage(s.values, float(s.time[-1] - s.time[0]), thickness=thickness,
                           curve=DNV_D_CATHODIC)
        out["fatigue"] = {"curve": res.curve, "signal": "max_total_stress (section envelope)",
                          "thickness_m": thickness, "miner_damage": res.damage,
                          "cycles": res.cycles, "max_range_pa": res.max_range,
                          "life_years_at_this_sea": res.life_years}
    return out


def format_summary(summary: dict[str, Any]) -> str:
    """Human-readable table of :func:`summarize`'s output."""
    lines = [f"{'signal':<30}{'max |x|':>14}{'RMS':>14}{'mean':>14}  dominant [Hz]"]
    for name, d in summary.items():
        if name == "fatigue":
            continue
        freqs = ", ".join(f"{f:.4g}" for f in d["dominant_frequencies_hz"])
        lines.append(f"{name + ' [' + d['unit'] + ']':<30}{d['max_abs']:14.5g}{d['rms']:14.5g}"
                     f"{d['mean']:14.5g}  {freqs}")
    if "fatigue" in summary:
        f = summary["fatigue"]
        lines.append(f"fatigue ({f['curve']}, {f['signal']}, t = {f['thickness_m'] * 1e3:g} mm): "
                     f"Miner damage {f['miner_damage']:.3g} over the record, {f['cycles']:.0f} "
                     f"cycles, largest range {f['max_range_pa'] / 1e6:.4g} MPa, life "
                     f"{f['life_years_at_this_sea']:.3g} years at this sea")
    return "\n".join(lines)


def mean_upcrossings(values: np.ndarray) -> int:
    """Cycles of a signal: how many times it crosses its mean upwards [-]."""
    x = np.asarray(values) - np.mean(values)
    return int(np.count_nonzero((x[:-1] < 0.0) & (x[1:] >= 0.0)))


def growth_ratio(values: np.ndarray) -> float:
    """max |x| over the last quarter of a record over max |x| over its first quarter [-]
    (about 1 for a stationary response, well above 1 for one that grows)."""
    x = np.abs(np.asarray(values))
    q = max(1, len(x) // 4)
    first = float(x[:q].max())
    return float(x[-q:].max()) / first if first > 0 else float("inf")
