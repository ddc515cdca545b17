"""One offline run of a layout with every tendon's fatigue counted as it goes (no rclpy).

The loop the ``layout`` command and a layout's sea state in ``assess fatigue`` share: the
tendons advance in blocks of :data:`LAYOUT_BLOCK` steps (one compiled call each), the total
stress at every section of every tendon is fed to that tendon's streaming rainflow counter
(:func:`~.analysis.design.fatigue_counter`, the tendon's own S-N curve, SCF and thickness) and
not kept, and the blocks' records are kept for the caller.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .analysis.design import fatigue_counter
from .analysis.fatigue import StreamingFatigue
from .model import SimulationError
from .model.budget import check_memory, record_bytes, stepper_bytes
from .model.coupled_platform import PLATFORM_COLUMNS
from .model.failure import Failure
from .model.layout import Layout
from .model.slack import SlackCounter, feed_slack, slack_counters
from .model.stepper import RECORD_COLUMNS
from .model.tendon_set import SUMMARY_COLUMNS, SetRecords, TendonSet

#: Steps of a layout run per compiled call (the tendons' records are gathered between calls).
LAYOUT_BLOCK = 5000


@dataclass
class LayoutRun:
    """What :func:`run_layout` leaves: the set, its blocks, the counters and the error."""

    tendons: TendonSet
    blocks: list[SetRecords] = field(default_factory=list)
    #: tendon name -> its counter, fed the total stress at its N + 1 sections [Pa]
    fatigue: dict[str, StreamingFatigue] = field(default_factory=dict)
    #: the divergence that stopped the run early (each tendon keeps the steps it made), or None
    error: SimulationError | None = None
    #: tendon name -> its slack events (:mod:`.model.slack`), against its static top tension
    slack: dict[str, SlackCounter] = field(default_factory=dict)

    @property
    def steps(self) -> int:
        """Steps run (the set's common count)."""
        return sum(len(b.summary) for b in self.blocks)

    @property
    def simulated_duration(self) -> float:
        """Time the counters saw [s]: the steps run times the step."""
        return self.steps * self.tendons.layout.base.time_step

    def damage_per_section(self) -> dict[str, np.ndarray]:
        """Every tendon's Miner damage at its N + 1 sections over the run (the rainflow
        residue counted as half cycles)."""
        return {name: counter.result()[0] for name, counter in self.fatigue.items()}


def layout_run_bytes(layout: Layout, duration: float) -> int:
    """Peak memory of :func:`run_layout` [bytes]: the tendons' steppers and the records,
    kept whole until written (and joined: twice)."""
    steps = int(round(duration / layout.base.time_step))
    columns = (len(layout.tendons) * len(RECORD_COLUMNS) + len(SUMMARY_COLUMNS)
               + len(PLATFORM_COLUMNS))
    return (sum(stepper_bytes(t.params) for t in layout.tendons)
            + 2 * record_bytes(steps, columns))


def run_layout(layout: Layout, duration: float, *, block: int = LAYOUT_BLOCK,
               failures: tuple[Failure, ...] | None = None) -> LayoutRun:
    """Run ``layout`` for ``duration`` [s] (rounded to whole steps), counting every tendon's
    fatigue; a divergence ends the run and is kept in :attr:`LayoutRun.error`. Refused
    (:func:`~.model.budget.check_memory`) before it starts if its records would not fit.

    Parameters
    ----------
    layout : Layout
        The tendons, their sea and platform.
    duration : float
        Simulated time [s], > 0.
    block : int
        Steps per compiled call.
    failures : tuple of Failure, optional
        The tendons that break and when (None: the layout's own).
    """
    steps = int(round(duration / layout.base.time_step))
    check_memory(layout_run_bytes(layout, duration),
                 f"layout {layout.name!r}: {len(layout.tendons)} tendons over {steps} steps")
    run = LayoutRun(TendonSet(layout, failures=failures),
                    fatigue={t.name: fatigue_counter(t.params) for t in layout.tendons})
    run.slack = slack_counters(run.tendons.layout.names, run.tendons.steppers)
    try:
        for start in range(0, steps, block):
            records = run.tendons.advance(min(block, steps - start), stresses=True)
            for name, history in records.stresses.items():
                run.fatigue[name].feed(history)
            records.stresses = None  # fed: not kept
            feed_slack(run.slack, records.tendons)
            run.blocks.append(records)
    except SimulationError as err:
        run.error = err
    return run


__all__ = ["LAYOUT_BLOCK", "LayoutRun", "layout_run_bytes", "run_layout"]
