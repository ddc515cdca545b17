"""``python -m tlp_tether_sim``: see :mod:`tlp_tether_sim.cli`."""

import os
import sys

if sys.argv[1:2] == ["modes"]:
    # modes solves one static problem and one eigenproblem: the compiled beam functions run
    # there as plain Python in ~0.05 s, where loading numba's compiled cache takes ~0.7 s
    # (its target context's first use); set before numba is imported
    os.environ.setdefault("NUMBA_DISABLE_JIT", "1")

from .cli import main  # noqa: E402  (after the switch above)

sys.exit(main())
