"""Slack events of a tendon and the snap that follows each (``axial_law: tension_only``).

A tendon is *slack* at a step when the least effective tension of its segments is zero or below
(record column ``min_effective_tension``: under ``tension_only`` a slack segment carries exactly
0). An event runs from the first slack step to the first step with every segment taut again;
its *snap* is the re-tensioning after it: the tension rises from 0 through the static tension to
a peak and comes back. The snap peak of an event is the largest top or segment tension (columns
``tension``, ``max_effective_tension``) from the event's start until the tension first falls
back below the static one after reaching it (or the next event begins, or the record ends),
reported with its ratio to the tendon's static top tension.

:class:`SlackCounter` counts them as the records stream in, block by block (the offline run
and the layout node use the same one), so an event or a snap may span blocks.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .stepper import COLUMN

#: The keys of one tendon's slack report (``layout --json``, the summary's JSON sidecar, the
#: layout node's /diagnostics with ``slack_`` before each).
SLACK_KEYS = ("events", "total_s", "longest_s", "snap_peak_n", "snap_peak_over_static",
              "slack_now")


@dataclass
class SlackCounter:
    """One tendon's slack events, fed its records' columns in time order.

    Parameters
    ----------
    static_tension : float
        The tendon's static top tension [N] (> 0), the snap peak's reference.
    """

    static_tension: float
    #: (start [s], end [s] or nan while slack, snap peak [N]) of every event so far
    events: list[tuple[float, float, float]] = field(default_factory=list)
    _slack: bool = False   # slack at the last step fed
    _snap: bool = False    # in the re-tensioning of the last event (its peak still open)
    _risen: bool = False   # the re-tensioning has reached the static tension

    def feed(self, time: np.ndarray, low: np.ndarray, high: np.ndarray) -> None:
        """Add steps: their ``time`` [s], least effective tension ``low`` [N] and largest top
        or segment tension ``high`` [N], each shape (S,)."""
        slack = np.asarray(low) <= 0.0
        high = np.asarray(high, dtype=float)
        if slack.size == 0:
            return
        cuts = np.concatenate(([0], np.flatnonzero(slack[1:] != slack[:-1]) + 1,
                               [slack.size]))
        for a, b in zip(cuts[:-1], cuts[1:]):  # runs of one state
            if slack[a]:
                if not self._slack:  # a new event (the last one's snap closed by it)
                    self._snap = False
                    self.events.append((float(time[a]), math.nan, -math.inf))
                self._peak(high[a:b])
                self._slack = True
                continue
            if self._slack:  # taut again: the event ends, its snap begins
                start, _, peak = self.events[-1]
                self.events[-1] = (start, float(time[a]), peak)
                self._slack, self._snap, self._risen = False, True, False
            if self._snap:
                self._follow(high[a:b])

    def _peak(self, high: np.ndarray) -> None:
        start, end, peak = self.events[-1]
        self.events[-1] = (start, end, max(peak, float(high.max())))

    def _follow(self, high: np.ndarray) -> None:
        """The re-tensioning over a taut run: up to the static tension, then until below it."""
        first = 0
        if not self._risen:
            up = np.flatnonzero(high >= self.static_tension)
            if up.size == 0:
                self._peak(high)
                return
            self._risen, first = True, int(up[0])
        down = np.flatnonzero(high[first:] < self.static_tension)
        stop = first + int(down[0]) if down.size else high.size
        self._peak(high[:max(stop, 1)])
        if down.size:
            self._snap = False

    def report(self, now: float | None = None) -> dict[str, Any]:
        """The events so far (JSON-ready, keys :data:`SLACK_KEYS`): their count, total and
        longest duration [s] (an event still slack counts up to ``now`` [s] if given), the
        largest snap peak [N] and its ratio to the static tension (None without an event)."""
        durations = [(now if math.isnan(end) and now is not None else end) - start
                     for start, end, _ in self.events]
        durations = [d for d in durations if not math.isnan(d)]
        peak = max((p for _, _, p in self.events), default=None)
        return dict(zip(SLACK_KEYS, (
            len(self.events), float(sum(durations)), float(max(durations, default=0.0)),
            peak, None if peak is None else peak / self.static_tension, self._slack)))


def slack_counters(names, steppers) -> dict[str, SlackCounter]:
    """A slack counter per tendon (``names``, their :class:`~.stepper.Stepper`) of a set at
    rest, against its static top tension now."""
    return {name: SlackCounter(float(s.tension)) for name, s in zip(names, steppers)}


def feed_slack(counters: dict[str, SlackCounter], records: dict[str, np.ndarray]) -> None:
    """Feed each tendon's counter its block of ``records`` (name -> rows, RECORD_COLUMNS); the
    snap's tension is the larger of the top tension and the largest segment's."""
    for name, rows in records.items():
        counters[name].feed(rows[:, COLUMN["time"]], rows[:, COLUMN["min_effective_tension"]],
                            np.maximum(rows[:, COLUMN["tension"]],
                                       rows[:, COLUMN["max_effective_tension"]]))


def slack_values(report: dict[str, Any]) -> dict[str, str]:
    """A tendon's slack report (:meth:`SlackCounter.report`) as /diagnostics key-values."""
    return {f"slack_{k}": ("none" if v is None else str(v).lower() if isinstance(v, bool)
                           else f"{v:.6g}") for k, v in report.items()}


__all__ = ["SLACK_KEYS", "SlackCounter", "feed_slack", "slack_counters", "slack_values"]
