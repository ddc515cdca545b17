"""Warm-up of numba's cache: every kernel the entry points use, compiled once per install,
and the package's Python bytecode.

``setup.py`` runs it when the package is installed (``colcon build``, ``pip install``),
``scripts/setup.sh`` for the editable venv, ``python -m tlp_tether_sim warm`` by hand; the cache
and its consistency with the sources are :mod:`tlp_tether_sim._numba_cache`'s. It lives apart
from that module because it imports the whole package, which the cache module (imported by the
package's ``__init__``) must not.

Bytecode: Python writes a module's ``.pyc`` at its first import, unless the environment says
not to (``PYTHONDONTWRITEBYTECODE``, set on some CI hosts and containers): then every process
compiles the package's sources again: 0.13 CPU s for the 44 modules the ``layout`` command
imports, 0.29 s for all 88 (``compile()`` of each, on the shared 2-core machine).
:func:`compile_bytecode` writes them regardless, as ``pip`` does for what it installs.
"""

from __future__ import annotations

import compileall
import time
from pathlib import Path

import numpy as np

PACKAGE = Path(__file__).resolve().parent


def compile_bytecode(package: Path = PACKAGE) -> bool:
    """Write the ``.pyc`` of every module of ``package`` that has none or a stale one (what
    ``compileall`` does: sources unchanged since are skipped); True if all compiled. A
    read-only install is left as it is (Python then compiles in memory, as before)."""
    try:
        return bool(compileall.compile_dir(str(package), quiet=1))
    except OSError:
        return False


def warm(nodes: int = 4) -> float:
    """Compile (or load from the cache) every kernel the entry points use, on tiny models:
    a force-driven and a platform-driven tendon (advance, step, relax, the RAO sums), a
    prescribed and a coupled tendon set (the shipped layout), each planar and in 3-D (an
    oblique or spread sea takes the 3-D tendon: 32 CPU s of compiling at its first start
    otherwise), streaming fatigue and the CSV writer; first the package's bytecode
    (:func:`compile_bytecode`). Returns the CPU seconds it took."""
    start = time.process_time()
    compile_bytecode()
    from .analysis.design import fatigue_counter
    from .analysis.fatigue import DamageRate
    from .model import Stepper, load_preset
    from .model.layout import Layout
    from .model.tendon_set import TendonSet
    from .writers import format_rows

    for model in ("planar", "spatial"):  # the 3-D tendon (an oblique or spread sea) too
        force = Stepper(load_preset("tether", nodes=nodes, tendon_model=model))
        force.advance(force.tension, steps=2)
        force.step(force.tension)
        moving = Stepper(load_preset("tlp_tendon", nodes=nodes, tendon_model=model))
        moving.relax()
        moving.advance(steps=2)
        moving.step()
    damage = DamageRate(fatigue_counter(moving.params))
    damage.counter.feed(np.zeros((4, nodes + 1)))
    damage.sample(0.1, 1.0)
    format_rows(np.zeros((2, 3)))
    for platform in ("prescribed", "coupled"):
        for model in ("planar", "spatial"):
            layout = Layout.load("mit_nrel_tlp_benchmark_layout.yaml",
                                 {"nodes": nodes, "tendon_model": model}, platform=platform)
            TendonSet(layout).advance(2, stresses=True)
    return time.process_time() - start

