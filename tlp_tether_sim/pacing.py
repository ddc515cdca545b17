"""Wall-clock pacing of a fixed-step simulation, without ROS (testable with a fake clock).

Each callback takes the steps that are due at the target real-time factor, but never works for
longer than ``budget`` seconds of wall time, so the other callbacks of the node (diagnostics,
services, commands) keep being served. When the budget runs out with steps still due, the
simulation has fallen behind: the backlog is dropped (sim time is re-anchored to the wall
clock rather than bursting to catch up), and the drop is counted.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Callable


@dataclass
class Pacer:
    """Decides how many steps one callback takes.

    Parameters
    ----------
    time_step : float
        Simulated time per step [s].
    real_time_factor : float
        Sim time per wall time [-]; 0 runs as fast as possible (``budget`` per callback).
    budget : float
        Most wall time one callback may spend stepping [s].
    max_steps : int
        Most steps one callback may take [-].
    clock : callable
        Monotonic wall clock [s] (a fake one in tests).

    Attributes
    ----------
    overruns : int
        Callbacks that ended with steps still due (fell behind).
    dropped_steps : int
        Steps that were due but dropped, in all.
    """

    time_step: float
    real_time_factor: float = 1.0
    budget: float = 0.05
    max_steps: int = 100000
    clock: Callable[[], float] = time.monotonic
    overruns: int = 0
    dropped_steps: int = 0
    _wall0: float = field(default=0.0, repr=False)
    _sim0: float = field(default=0.0, repr=False)

    def anchor(self, sim_time: float) -> None:
        """Tie ``sim_time`` [s] to the wall clock now (after start, reset, resume, re-rate)."""
        self._wall0 = self.clock()
        self._sim0 = sim_time

    def due(self, sim_time: float) -> int:
        """Steps due now to keep the real-time factor [-] (``max_steps`` when unpaced)."""
        if self.real_time_factor <= 0.0:
            return self.max_steps
        target = self._sim0 + (self.clock() - self._wall0) * self.real_time_factor
        return max(0, int(math.floor((target - sim_time) / self.time_step + 1e-9)))

    def run(self, sim_time: float, step: Callable[[], bool]) -> int:
        """Take the due steps by calling ``step()``, within the budget; returns steps taken.

        ``step()`` advances the simulation by one step and returns False to stop early (e.g.
        the solution failed). ``sim_time`` is the simulated time before the first step [s].
        """
        start = self.clock()
        due = min(self.due(sim_time), self.max_steps)
        done = 0
        while done < due and self.clock() - start < self.budget:
            if not step():
                return done
            done += 1
        if self.real_time_factor > 0.0:
            behind = self.due(sim_time + done * self.time_step)
            if done < due or behind > self.max_steps:
                self.overruns += 1
                self.dropped_steps += behind
                self.anchor(sim_time + done * self.time_step)
        return done
