#!/usr/bin/env bash
# Set up everything in ./.venv (idempotent): pinned dependencies and the package in editable mode.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
  "$PY" -m venv .venv
fi
stamp=.venv/.installed-$(cat requirements.txt requirements-dev.txt setup.py | sha1sum | cut -c1-12)
if [ ! -f "$stamp" ]; then
  echo "setting up .venv (pinned requirements, about a minute; log in .venv/install.log) ..."
  {
    .venv/bin/python -m pip install -q --upgrade pip &&
    .venv/bin/python -m pip install -q -r requirements-dev.txt &&
    .venv/bin/python -m pip install -q --no-deps -e .
  } > .venv/install.log 2>&1 || { cat .venv/install.log; echo "set-up failed" >&2; exit 1; }
  touch "$stamp"
fi
# numba compiles the kernels once and caches them beside the sources
.venv/bin/python -c "import tlp_tether_sim.model as m; s = m.Stepper(m.load_preset('tether', nodes=4)); s.advance(s.tension, steps=2)"
