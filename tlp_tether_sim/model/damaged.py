"""The damaged condition of a coupled layout: the platform held by the tendons left after one
(or more) is lost, as API RP 2T and DNV-OS-C105 check it.

* **Statics**: the coupled static equilibrium of the layout without the lost tendons
  (:meth:`.CoupledPlatform.settle`: the hull's loads against the remaining tendons' static
  forces, nonlinear), its offset from the intact one, and the linear prediction
  dxi = K_d^-1 dF (K_d the damaged layout's restoring: hydrostatics and the remaining
  tendons as springs, :func:`.tendon_stiffness.layout_stiffness`; dF the lost tendons' static
  force on the hull at the intact equilibrium, reversed). Planar tendons solve surge, heave
  and pitch only: the lost tendons' force in sway, roll and yaw (a tendon off the x-z plane
  leaves a roll moment) is reported as ``unbalanced``, not answered.
* **Periods**: the damaged layout's six (:func:`.coupled_platform.platform_modes`).
* **A run's transient** (:func:`failure_report`): the break, and every remaining tendon's peak
  top tension after it against its damaged static tension.
* **While a run goes on** (:class:`DamagedInBackground`): the damaged condition of the tendons
  broken so far, computed in a worker thread (about 1 CPU s for the benchmark: two settled
  sets and their periods), so a paced run keeps its steps meanwhile.
"""

from __future__ import annotations

import math
import os
import threading
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from .coupled_platform import PLATFORM_DOFS
from .failure import RELEASE_TIME
from .layout import Layout
from .parameters import ParameterError
from .stepper import COLUMN
from .tendon_set import TendonSet
from .tendon_stiffness import layout_stiffness


@dataclass
class DamagedCondition:
    """The static damaged condition of a coupled layout; arrays per :data:`PLATFORM_DOFS`."""

    lost: tuple[str, ...]
    intact_position: np.ndarray  # (6,) intact static position [m, rad]
    position: np.ndarray         # (6,) damaged static position [m, rad]
    linear_offset: np.ndarray    # (6,) K_d^-1 dF on the solved DOFs [m, rad]
    lost_force: np.ndarray       # (6,) dF: the lost tendons' static force reversed [N, N m]
    unbalanced: np.ndarray       # (6,) dF in the DOFs not solved (planar tendons) [N, N m]
    intact_tensions: dict[str, float]  # every tendon's intact static top tension [N]
    tensions: dict[str, float]   # every remaining tendon's damaged static top tension [N]
    vertical_sum: float          # the remaining tendons' vertical pull on the hull [N]
    net_buoyancy: float          # the hull's buoyancy less its weight at ``position`` [N]
    periods: np.ndarray          # (6,) the damaged layout's periods [s]
    intact_periods: np.ndarray   # (6,) [s]

    @property
    def offset(self) -> np.ndarray:
        """The damaged static position less the intact one (6,) [m, rad]."""
        return self.position - self.intact_position

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready figures (SI units; the rotations in rad)."""
        def per_dof(values) -> dict[str, float]:
            return {d: float(v) for d, v in zip(PLATFORM_DOFS, values)}

        return {"lost": list(self.lost),
                "static_offset": per_dof(self.offset),
                "static_offset_linear_prediction": per_dof(self.linear_offset),
                "static_position": per_dof(self.position),
                "unbalanced_force_not_solved": per_dof(self.unbalanced),
                "static_tension_n": dict(self.tensions),
                "intact_static_tension_n": dict(self.intact_tensions),
                "remaining_vertical_pull_n": self.vertical_sum,
                "net_buoyancy_n": self.net_buoyancy,
                "periods_s": per_dof(self.periods),
                "intact_periods_s": per_dof(self.intact_periods)}


def _static_forces(tendons: TendonSet) -> dict[str, np.ndarray]:
    """Each tendon's static force on the hull (6,) about the reference point [N, N m] in a
    settled set (the connector's reaction, on its rest position)."""
    out = {}
    for t, s in zip(tendons.layout.tendons, tendons.steppers):
        u, v = s.unit.scratch.top[2:4]  # the connector's force on the tendon (axial, along x)
        f = np.array([-v, 0.0, -u])
        r = np.array([t.x, t.y, t.connector_height])
        out[t.name] = np.concatenate([f, np.cross(r, f)])
    return out


def damaged_condition(layout: Layout, lost: tuple[str, ...],
                      kinematics: int | None = None) -> DamagedCondition:
    """The damaged condition of the coupled ``layout`` without the tendons ``lost``
    (``kinematics``: the connectors', :class:`~.TendonSet`'s)."""
    if not layout.coupled:
        raise ParameterError(f"layout {layout.name!r}: the damaged condition needs a coupled "
                             "platform (platform: coupled, a hull)")
    intact = TendonSet(layout, kinematics=kinematics, failures=())
    c = intact.coupled
    layout = layout.without(*lost)
    damaged = TendonSet(layout, kinematics=c.kinematics, failures=())
    d = damaged.coupled
    forces = _static_forces(intact)
    lost_force = -sum(forces[n] for n in lost)
    active = c.active
    # the remaining tendons' springs about the intact equilibrium: their static tensions
    # there (the pretension's -T z moment of each), the lost one's taken away
    tensions = {n: float(s.tension) for n, s in zip(intact.layout.names, intact.steppers)}
    about = replace(layout, tendons=tuple(
        replace(t, params=t.params.replace(tension=tensions[t.name])) for t in layout.tendons))
    k = c.hull.hydrostatic_stiffness() + layout_stiffness(about, "springs")
    linear = np.zeros(6)
    linear[active] = np.linalg.solve(k[np.ix_(active, active)], lost_force[active])
    unbalanced = lost_force.copy()
    unbalanced[active] = 0.0
    pull = sum(s.unit.scratch.top[2] for s in damaged.steppers)
    xi = d.static_position
    buoyancy = float(d._hull_load()[2] - (d.hull.hydrostatic_stiffness() @ xi)[2])
    return DamagedCondition(tuple(lost), c.static_position.copy(), xi.copy(), linear,
                            lost_force, unbalanced,
                            tensions,
                            {n: float(s.tension) for n, s in zip(layout.names,
                                                                 damaged.steppers)},
                            float(pull), buoyancy, d.modes.periods.copy(),
                            c.modes.periods.copy())


def failure_report(tendons: TendonSet, records: dict[str, np.ndarray],
                   condition: DamagedCondition | None = None) -> dict[str, Any]:
    """A run's failures (JSON-ready): each failure asked for and when it broke, and, once a
    tendon broke, the damaged condition of the broken ones (``condition``, computed when not
    given) and every remaining tendon's peak top tension after the first break, its ratio to
    its damaged static tension and its dynamic rise (peak less intact static) over the static
    one (damaged less intact static: 1 to 2 for a sudden loss in calm water, undamped).

    ``records``: each tendon's rows of the run (name -> (S, len(RECORD_COLUMNS))).
    """
    broken = tendons.broken
    asked = {f.tendon: f for f in tendons.failures}
    out: dict[str, Any] = {"failures": [
        {"tendon": name, "given": asked[name].label if name in asked else "requested",
         "release_time_s": asked[name].release_time if name in asked else RELEASE_TIME,
         "broken_at_s": broken[name][0] if name in broken else None,
         "tension_at_break_n": broken[name][1] if name in broken else None}
        for name in list(asked) + [n for n in broken if n not in asked]]}
    if not broken:
        return out
    if condition is None:
        condition = damaged_condition(tendons.layout, tuple(broken),
                                      tendons.coupled.kinematics)
    first = min(t for t, _ in broken.values())
    remaining = {}
    for name, static in condition.tensions.items():
        rec = records[name]
        after = rec[:, COLUMN["time"]] > first
        tension = rec[after, COLUMN["tension"]]
        if not tension.size:
            continue
        intact = condition.intact_tensions[name]
        rise = static - intact
        peak = float(tension.max() if rise >= 0.0 else tension.min())
        remaining[name] = {"peak_tension_n": peak, "damaged_static_tension_n": static,
                           "peak_over_damaged_static": peak / static,
                           "dynamic_over_static_rise": ((peak - intact) / rise
                                                        if rise != 0.0 else math.nan)}
    out["damaged"] = condition.to_dict()
    out["remaining"] = remaining
    return out


class DamagedInBackground:
    """The damaged condition of a coupled ``layout`` for the tendons broken so far, computed
    in one worker thread of its own (niced where the system allows), asked for again when
    more tendons break and forgotten by :meth:`clear`.

    Parameters
    ----------
    layout : Layout
        The intact coupled layout.
    kinematics : int, optional
        The connectors' kinematics (:class:`~.TendonSet`'s).
    """

    def __init__(self, layout: Layout, kinematics: int | None = None) -> None:
        self.layout, self.kinematics = layout, kinematics
        self.lost: tuple[str, ...] = ()
        self._future: Future | None = None
        self._pool: ThreadPoolExecutor | None = None

    def ask(self, lost: tuple[str, ...]) -> None:
        """Compute the damaged condition without ``lost`` unless it is the one asked last."""
        if lost == self.lost:
            return
        self.lost = lost
        if self._pool is None:  # started at the first break: an intact run has no thread
            self._pool = ThreadPoolExecutor(1, thread_name_prefix="damaged",
                                            initializer=_nice_thread)
        self._future = self._pool.submit(damaged_condition, self.layout, lost, self.kinematics)

    def result(self) -> DamagedCondition | Exception | None:
        """The condition of :attr:`lost` when computed, the error that stopped it, or None
        (nothing asked, or not done yet)."""
        future = self._future
        if future is None or not future.done():
            return None
        err = future.exception()
        return future.result() if err is None else err

    def clear(self) -> None:
        """Forget the condition (the run starts again intact); a computation under way
        finishes unread."""
        self.lost, self._future = (), None

    def close(self) -> None:
        """Stop the worker thread once its computation (if any) is done."""
        if self._pool is not None:
            self._pool.shutdown(wait=False, cancel_futures=True)
            self._pool = None


def _nice_thread() -> None:
    """Lower the worker thread's priority (Linux: per thread), so that on busy cores the
    paced thread goes first."""
    try:
        tid = threading.get_native_id()
        os.setpriority(os.PRIO_PROCESS, tid, min(os.getpriority(os.PRIO_PROCESS, tid) + 10, 19))
    except (AttributeError, OSError):  # not Linux, or not allowed: the default priority
        pass


__all__ = ["DamagedCondition", "DamagedInBackground", "damaged_condition", "failure_report"]
