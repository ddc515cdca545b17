"""What a platform-motion stream may do to the tendon (no rclpy): the tendon's own guard decides.

A ``platform_motion`` stream is an outside command like ``tension_command``: any node on the
graph can send it. Its speed is limited by :class:`~..model.motion.MotionLimiter` (surge,
sway, heave, pitch and roll rate); that alone let a 0.5 m heave step reach 1.12-1.39 x yield on the
``tlp_tendon`` (EA/L = 74 MN/m: 0.5 m is 37 MN, nine times its pretension). So the
connector's position goes through the tendon's :class:`~.guard.TensionGuard` as well: its
quasi-static stretch e = heave + (surge^2 + sway^2) / (2 L) is the end-tension change k e
(k = EA/L, the rod's axial stiffness; the offset term is the set-down geometry of a taut
tendon, the same for an offset in any horizontal direction) that the guard
lets through each step, with the stress and unloading bounds it applies to tension commands
(the model's own step response, the peak of the last 10 s, every change within four periods of
the first axial mode) and no slew limit of its own (the speed limits are the slew). What the
guard cuts comes off the heave, with its rate and acceleration from the applied positions, so
position, velocity and acceleration stay consistent; each limited step is counted.
"""

from __future__ import annotations

import math

import numpy as np

from ..model.kernels import (DRIVE_COLUMNS, DRIVE_HEAVE, DRIVE_HEAVE_ACCELERATION,
                             DRIVE_HEAVE_RATE, DRIVE_SURGE, DRIVE_SWAY)
from ..model.parameters import TetherParameters
from .guard import TensionGuard


class MotionGuard:
    """Bounds the connector's sampled position by the tendon's tension guard.

    Parameters
    ----------
    params : TetherParameters
        The tendon (``top_boundary: motion``); ``tension`` is the top tension at the neutral
        connector [N].
    """

    def __init__(self, params: TetherParameters) -> None:
        # the guard's step response is the force-driven tendon's (the same mesh and step)
        self.guard = TensionGuard(params.replace(top_boundary="force"))
        self.guard.rate_step = math.inf
        self.stiffness = params.axial_stiffness / params.length  # k [N/m]
        self.length = params.length
        self.reference = params.tension
        self.limited = 0
        self.reset()

    def set_down(self, row: np.ndarray) -> float:
        """Stretch of the tendon by the connector's horizontal offset in ``row`` [m] (second
        order: (surge^2 + sway^2) / (2 L))."""
        return float((row[DRIVE_SURGE] ** 2 + row[DRIVE_SWAY] ** 2) / (2.0 * self.length))

    def stretch(self, row: np.ndarray) -> float:
        """Quasi-static stretch of the tendon by the connector's offset in ``row`` [m]."""
        return float(row[DRIVE_HEAVE]) + self.set_down(row)

    def reset(self, row: np.ndarray | None = None) -> None:
        """Start from the connector's drive row ``row`` (neutral at rest by default)."""
        self._last = np.zeros(DRIVE_COLUMNS) if row is None else np.array(row)
        self.guard.reset(self.reference + self.stiffness * self.stretch(self._last))

    def limit(self, row: np.ndarray, dt: float, utilisation: float,
              min_axial_force: float) -> np.ndarray:
        """The drive row applied at the end of the next step for the ``row`` wanted, given
        the tendon's utilisation [-] and least axial force [N] now."""
        out = np.array(row, dtype=float)
        k = self.stiffness
        wanted = self.reference + k * self.stretch(out)
        applied = self.guard.next(wanted, utilisation, min_axial_force)
        if self.guard.limited:
            heave = (applied - self.reference) / k - self.set_down(out)
            rate = (heave - self._last[DRIVE_HEAVE]) / dt
            out[DRIVE_HEAVE_ACCELERATION] = (rate - self._last[DRIVE_HEAVE_RATE]) / dt
            out[DRIVE_HEAVE], out[DRIVE_HEAVE_RATE] = heave, rate
            self.limited += 1
        self._last = out
        return out


__all__ = ["MotionGuard"]
