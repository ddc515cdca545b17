"""Command guard: what an outside tension command may do to the tendon (no rclpy).

A command has already been checked against [tension_min, tension_max] (finite, in range). The
guard then turns the commanded tension into the tension applied at each step:

1. **Slew limit**: the applied tension moves towards the command at most at
   ``tension_rate_limit`` [N/s], as a real tensioner does. A square wave at the first axial mode
   (5 Hz on the 260 m tether) then becomes a small triangle wave instead of a resonant hammer.
2. **Stress guard**: a rise is limited so that the utilisation cannot exceed
   ``utilisation_trip``, and a fall so that the axial force cannot fall below zero anywhere
   (unloading). The bound is the superposition of linear step responses. The guard measures
   the model's own response to a small step dT in end tension (calm sea, same mesh and step):
   the axial stress anywhere rises by at most ``rise`` dT/A and falls by at most ``fall`` dT/A
   over ``PEAK_HOLD`` seconds (``rise_early``, ``fall_early`` within four periods of the first
   axial mode). (A continuous rod gives 2 and 0; the discrete lattice rings above its front,
   2.65 and 0.58 on the 260 m tether, 2.52 and 0.43 within the four periods.) The future peak
   utilisation is then bounded by the peak of the last ``PEAK_HOLD`` seconds (which holds the
   free oscillation already there; a free oscillation of several modes beats, so a few periods
   would not show its peak) plus, for every change made within the last window of four
   periods of the first axial mode (at least two steps), ``rise`` |dT| for a rise and ``fall``
   |dT| for a fall, and for every older change within the hold what its response adds after
   the four periods, (``rise`` - ``rise_early``) |dT| and (``fall`` - ``fall_early``) |dT|
   (the beating modes take it higher later: with the window's figures alone the fast
   tensioner's attack reached 1.08 times the trip level), over A sigma_allow; the least axial
   force mirrors it. Tested: the attack
   of the safety issue stays below the trip level with the default slew rate and with ten
   times it; with no slew limit at all the bound overshoots by 0.4 % (see the README).

The utilisation is the code check's (:mod:`~tlp_tether_sim.model.code_check`): the larger of
von Mises, with the pressure's hoop and radial stresses, and hydrostatic collapse. The bound
still holds for it: collapse does not depend on the tension, and the von Mises term,
scale sqrt((|sigma_a + s| + beta sigma_b)^2 + c), changes by at most ``scale`` times a change of
the effective axial stress sigma_a (its slope in |sigma_a + s| is below 1), where the old
|sigma_a| + sigma_b changed by 1 / allowable times it: ``scale`` (gamma_E / allowable in the
partial-factor format) replaces 1 / allowable. (In that format s < 0, the functional part
being factored less than the environmental: a fall raises the utilisation where
0 < sigma_a < -s, near slack, which the unloading guard keeps the tendon away from.)

Waves raise the stress on their own; the guard only stops a command from adding to it.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

from ..model.parameters import TetherParameters

#: Periods of the first axial mode in the guard's window and in the step-response measurement.
WINDOW_PERIODS = 4.0
#: How long the peak utilisation and the least axial force are held [s]: a free oscillation of
#: several modes beats, so its peak over a few periods is not its peak over the future.
PEAK_HOLD = 10.0


def step_response_bounds(params: TetherParameters, steps: int, early: int
                         ) -> tuple[float, float, float, float]:
    """Largest rise and fall of the axial stress anywhere after a small step in end tension.

    Parameters
    ----------
    params : TetherParameters
        The model (mesh, time step, tension); run here in a calm sea.
    steps : int
        Steps to follow the response.
    early : int
        Steps of the first part of the response (the guard's window).

    Returns
    -------
    rise, fall, rise_early, fall_early : float
        max over nodes and time of +/- (sigma_a(t) - sigma_a(0)) / (dT / A) [-] over all the
        steps, then over the first ``early``; a rise is at least 1 (the static change).
    """
    from ..model.stepper import Stepper

    p = params.replace(significant_wave_height=0.0)
    s = Stepper(p)
    before = s.stresses()[0]
    d_t = 1e-3 * max(p.tension, 1e-3 * p.tension_max, 1.0)
    rise = fall = 0.0
    first = None
    for k in range(steps):
        s.step(p.tension + d_t)
        change = (s.stresses()[0] - before) * p.area / d_t
        rise, fall = max(rise, float(change.max())), max(fall, float(-change.min()))
        if k + 1 == early:
            first = (max(rise, 1.0), fall)
    first = first or (max(rise, 1.0), fall)  # early beyond steps: all of them
    return max(rise, 1.0), fall, first[0], first[1]


class _Window:
    """The last ``size`` values: their largest, least and sum in O(1) per step."""

    def __init__(self, size: int) -> None:
        self.size = size
        self._values: deque[float] = deque()
        self._high: deque[tuple[int, float]] = deque()  # decreasing: front is the largest
        self._low: deque[tuple[int, float]] = deque()   # increasing: front is the least
        self._count = 0
        self.sum = 0.0

    def push(self, value: float) -> None:
        k = self._count
        self._count += 1
        self._values.append(value)
        self.sum += value
        if len(self._values) > self.size:
            self.sum -= self._values.popleft()
        if k % 4096 == 0:
            self.sum = math.fsum(self._values)  # no drift from the running sum
        while self._high and self._high[-1][1] <= value:
            self._high.pop()
        while self._low and self._low[-1][1] >= value:
            self._low.pop()
        self._high.append((k, value))
        self._low.append((k, value))
        for ends in (self._high, self._low):
            if ends[0][0] <= k - self.size:
                ends.popleft()

    @property
    def largest(self) -> float:
        return self._high[0][1]

    @property
    def least(self) -> float:
        return self._low[0][1]


@dataclass
class GuardCounters:
    """Steps in which each limit acted since the last reset."""

    rate_limited: int = 0
    stress_limited: int = 0
    unloading_limited: int = 0


class TensionGuard:
    """Applied end tension from commands: slew limit, then the stress and unloading guard.

    Parameters
    ----------
    params : TetherParameters
        Uses ``tension`` (initial applied tension [N]), ``tension_rate_limit`` [N/s],
        ``utilisation_trip`` [-], the code check's slope (``allowable_stress`` [Pa] and the
        format's factors), ``area`` [m^2], ``time_step`` [s].
    """

    def __init__(self, params: TetherParameters) -> None:
        # here: the modules of the compiled kernels (numba), which a controller does not need
        from ..model.beam import first_axial_omega
        from ..model.code_check import utilisation_per_axial_stress

        self.rate_step = params.tension_rate_limit * params.time_step  # [N per step]
        self.trip = params.utilisation_trip
        # utilisation per newton of end tension at most, for the bound on a rise
        self.per_newton = utilisation_per_axial_stress(params) / params.area
        period = 2.0 * math.pi / first_axial_omega(params)
        self.window = max(2, int(math.ceil(WINDOW_PERIODS * period / params.time_step)))
        # the response of a step followed for as long as the peak is held, and within the
        # window: later, the lattice's modes beating take it 5 % higher on the tether, its
        # fall 36 %, which a change that has left the window may still add to the peak
        self.hold = max(self.window, int(math.ceil(PEAK_HOLD / params.time_step)))
        self.rise, self.fall, self.rise_early, self.fall_early = step_response_bounds(
            params, self.hold, self.window)
        self._dt = params.time_step
        self.reset(params.tension)

    def reset(self, tension: float) -> None:
        """Start again from ``tension`` [N] with empty windows and zero counters."""
        self.applied = float(tension)
        self.counters = GuardCounters()
        self._peak = _Window(self.hold)     # utilisation per step
        self._low = _Window(self.hold)      # least axial force per step [N]
        self._rises = _Window(self.window)  # rise per step [N]
        self._falls = _Window(self.window)  # fall per step [N]
        self._late_rises = _Window(self.hold)
        self._late_falls = _Window(self.hold)
        self.limited = False

    def next(self, command: float, utilisation: float, min_axial_force: float) -> float:
        """Tension to apply in the next step [N].

        Parameters
        ----------
        command : float
            Requested tension [N] (finite, within the command limits).
        utilisation : float
            The code check's largest utilisation over the length now [-].
        min_axial_force : float
            Least axial force over the length now [N] (negative: compression).
        """
        self._peak.push(utilisation)
        self._low.push(min_axial_force)
        delta = command - self.applied
        if abs(delta) > self.rate_step:
            delta = math.copysign(self.rate_step, delta)
            self.counters.rate_limited += 1
        rises, falls = self._rises.sum, self._falls.sum
        late_rises, late_falls = self._late_rises.sum, self._late_falls.sum
        rise, fall = self.rise_early, self.fall_early
        late_rise, late_fall = self.rise - rise, self.fall - fall
        # bounds on the future peak utilisation and least axial force from what is committed:
        # a change within the window up to its response's largest over the hold, one older up
        # to what its response adds after the window
        up = rise * rises + fall * falls + late_rise * late_rises + late_fall * late_falls
        down = fall * rises + rise * falls + late_fall * late_rises + late_rise * late_falls
        high = self._peak.largest + self.per_newton * up
        low = self._low.least - down
        self.limited = False
        if delta > 0.0:
            allowed = min(max(self.trip - high, 0.0) / (self.rise * self.per_newton),
                          max(low, 0.0) / max(self.fall, 1e-12))
            if delta > allowed:
                delta = allowed
                self.counters.stress_limited += 1
                self.limited = True
        elif delta < 0.0:
            allowed = min(max(low, 0.0) / self.rise,
                          max(self.trip - high, 0.0) / max(self.fall * self.per_newton, 1e-300))
            if -delta > allowed:
                delta = -allowed
                self.counters.unloading_limited += 1
                self.limited = True
        for window, value in ((self._rises, max(delta, 0.0)), (self._falls, max(-delta, 0.0)),
                              (self._late_rises, max(delta, 0.0)),
                              (self._late_falls, max(-delta, 0.0))):
            window.push(value)
        self.applied += delta
        return self.applied

