"""Rainflow counting (the ``rainflow`` library) and Miner's rule with a DNV-RP-C203 S-N curve."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import rainflow


@dataclass(frozen=True)
class SNCurve:
    """Two-slope S-N curve N = a S^-m (S in MPa), after DNV-RP-C203 (2016), Table 2-2.

    Attributes
    ----------
    name : str
    m1, log_a1 : float
        Slope and log10(a) for N <= ``n_knee``.
    m2, log_a2 : float
        Slope and log10(a) for N > ``n_knee``.
    n_knee : float
        Cycles at the change of slope.
    t_ref, k : float
        Reference thickness [m] and thickness exponent: ranges scale by (t / t_ref)^k.
    """

    name: str
    m1: float
    log_a1: float
    m2: float
    log_a2: float
    n_knee: float
    t_ref: float
    k: float

    def cycles_to_failure(self, stress_range_mpa: np.ndarray, thickness: float) -> np.ndarray:
        """N(S) for ranges in MPa on a section of ``thickness`` [m]."""
        s = np.asarray(stress_range_mpa, dtype=float) * max(1.0, (thickness / self.t_ref)) ** self.k
        with np.errstate(divide="ignore"):
            n1 = 10.0 ** self.log_a1 * s ** -self.m1
            n2 = 10.0 ** self.log_a2 * s ** -self.m2
        return np.where(n1 <= self.n_knee, n1, n2)


#: DNV-RP-C203 curve D, seawater with cathodic protection (girth welds of tendons, one side).
DNV_D_CATHODIC = SNCurve("DNV-RP-C203 D (seawater, cathodic protection)", 3.0, 11.764, 5.0,
                         15.606, 1.0e6, 0.025, 0.20)


@dataclass
class FatigueResult:
    """Miner damage of a stress history and the cycles behind it."""

    curve: str
    damage: float
    duration: float
    cycles: float
    max_range: float

    @property
    def life_years(self) -> float:
        """Duration / damage, in years of the same sea (inf with no damage)."""
        return math.inf if self.damage <= 0 else self.duration / self.damage / (365.25 * 86400)


def miner_damage(stress: np.ndarray, duration: float, *, thickness: float,
                 curve: SNCurve = DNV_D_CATHODIC) -> FatigueResult:
    """Rainflow-count ``stress`` [Pa] and sum n/N (half cycles count 1/2).

    Parameters
    ----------
    stress : ndarray, shape (S,)
        Stress history at one section [Pa].
    duration : float
        Time the history covers [s].
    thickness : float
        Wall thickness for the thickness correction [m].
    """
    cycles = list(rainflow.count_cycles(np.asarray(stress, dtype=float) / 1e6))
    if not cycles:
        return FatigueResult(curve.name, 0.0, duration, 0.0, 0.0)
    ranges = np.array([c[0] for c in cycles])
    counts = np.array([c[1] for c in cycles])
    damage = float(np.sum(counts / curve.cycles_to_failure(ranges, thickness)))
    return FatigueResult(curve.name, damage, duration, float(counts.sum()), float(ranges.max() * 1e6))


def most_loaded_section(stress_history: np.ndarray, duration: float, *, thickness: float,
                        x: np.ndarray | None = None,
                        curve: SNCurve = DNV_D_CATHODIC) -> tuple[int, FatigueResult, np.ndarray]:
    """Miner damage at every section of a (S, K) stress history [Pa]; the worst one.

    Returns
    -------
    index : int
        Section with the largest damage.
    result : FatigueResult
        Its damage and cycles.
    damage : ndarray, shape (K,)
        Damage of every section over ``duration``.
    """
    results = [miner_damage(stress_history[:, k], duration, thickness=thickness, curve=curve)
               for k in range(stress_history.shape[1])]
    damage = np.array([r.damage for r in results])
    k = int(np.argmax(damage))
    return k, results[k], damage
