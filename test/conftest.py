"""Test set-up: each run on its own DDS domain, discovery on this machine only."""

import os
import random
import sys
from pathlib import Path

os.environ.setdefault("ROS_DOMAIN_ID", str(random.randint(1, 100)))
os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
sys.path.insert(0, str(Path(__file__).resolve().parent))

from tlp_tether_sim.warm import compile_bytecode  # noqa: E402  (after the path above)

# the suite starts the package in a hundred subprocesses: each would compile its sources again
# where the environment forbids writing bytecode (PYTHONDONTWRITEBYTECODE); once here instead
compile_bytecode()
