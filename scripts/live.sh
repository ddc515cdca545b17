#!/usr/bin/env bash
# Set up (if needed) and run the main job: simulator + controller on the 260 m tether, live,
# printing tip displacement, stress and tension once a second. Extra arguments go to
# `python -m tlp_tether_sim live` (e.g. --duration 60 --ros-args -p mode:=feedback).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export ROS_AUTOMATIC_DISCOVERY_RANGE=${ROS_AUTOMATIC_DISCOVERY_RANGE:-LOCALHOST}
exec .venv/bin/python -m tlp_tether_sim live "$@"
