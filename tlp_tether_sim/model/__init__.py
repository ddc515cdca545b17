"""Physics core of tlp_tether_sim: numpy, scipy and numba only (no rclpy).

The names below are imported from their modules at their first use (PEP 562), so that a
part of the package that needs only the parameters (the controller node, the command line
while it parses) does not import numba and scipy with the compiled kernels (README,
*Start-up*).
"""

from __future__ import annotations

import importlib
from typing import Any

#: Each exported name -> the module of the package that defines it.
_EXPORTS = {
    "Beam": "beam",
    "Modes": "modes", "natural_frequencies": "modes",
    "SPECS": "parameters", "TONNE_FORCE": "parameters", "ParameterError": "parameters",
    "TetherParameters": "parameters",
    "PRESETS": "presets", "load_preset": "presets", "load_parameter_file": "presets",
    "static_equilibrium": "statics",
    "RECORD_COLUMNS": "stepper", "RECORD_UNITS": "stepper", "Records": "stepper",
    "SimulationError": "stepper", "Stepper": "stepper",
    "WaveField": "waves",
}

__all__ = list(_EXPORTS)


def __getattr__(name: str) -> Any:
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(f".{module}", __name__), name)
    globals()[name] = value  # once: later lookups do not come here
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_EXPORTS))
