"""``python -m tlp_tether_sim``: see :mod:`tlp_tether_sim.cli`."""

import sys

from .cli import main

sys.exit(main())
