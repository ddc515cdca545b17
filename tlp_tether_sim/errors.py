"""The package's errors, importable without the model (no numba, no rclpy):
:mod:`tlp_tether_sim.files` reads files for the model and must not import it first, and the
command line parses its arguments before it imports the model."""

from __future__ import annotations

from typing import Any


class ParameterError(ValueError):
    """A parameter is unknown, of the wrong type or out of its allowed range."""


class SimulationError(RuntimeError):
    """The solution diverged or became non-finite; the stepper must be reset.

    Parameters
    ----------
    message : str
        What failed, where and when.
    records : Records or ndarray, optional
        The rows completed before the failure (a block of
        :meth:`~.model.stepper.Stepper.advance`), or None (a single step, a start-up that
        failed).
    """

    def __init__(self, message: str, *, records: Any = None) -> None:
        super().__init__(message)
        self.records = records
