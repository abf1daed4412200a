#!/usr/bin/env bash
# The Python test environment: a virtual environment in target/py-venv holding
# the pinned tools the Python package's tests need (maturin builds the
# package, numpy, MuJoCo's PyPI wheel, which ships libmujoco, and pytest).
# Made when missing, remade when its pins (this file's PINS line) changed.
# DUALARM_PYTHON picks the interpreter (default python3, >= 3.9).
set -euo pipefail
cd "$(dirname "$0")/../.."
PINS="maturin==1.16.0 numpy==2.4.6 mujoco==3.17.0 pytest==9.2.0 pin==4.1.0 example-robot-data==6.0.0 hypothesis==6.170.15"
VENV="${DUALARM_VENV:-$PWD/target/py-venv}"
PY="${DUALARM_PYTHON:-python3}"

if [ -x "$VENV/bin/python" ] && [ "$(cat "$VENV/.dualarm-pins" 2>/dev/null)" = "$PINS" ]; then
    echo "python venv: $VENV ($PINS)"
    exit 0
fi
command -v "$PY" >/dev/null || { echo "missing: $PY (Python >= 3.9 with venv; apt-get install python3 python3-venv, or set DUALARM_PYTHON)" >&2; exit 1; }
"$PY" -c 'import sys; sys.exit(sys.version_info < (3, 9))' \
    || { echo "missing: Python >= 3.9 ($PY is $("$PY" -V 2>&1)); set DUALARM_PYTHON to a newer interpreter" >&2; exit 1; }
rm -rf "$VENV"
"$PY" -m venv "$VENV" 2>/dev/null \
    || { echo "missing: the venv module of $PY (apt-get install python3-venv)" >&2; exit 1; }
"$VENV/bin/python" -m pip install --quiet --disable-pip-version-check $PINS \
    || { "$VENV/bin/python" -m pip install --quiet --disable-pip-version-check $PINS; } \
    || { echo "missing: Python packages $PINS (pip could not install them into $VENV; PyPI must be reachable)" >&2; rm -rf "$VENV"; exit 1; }
echo "$PINS" > "$VENV/.dualarm-pins"
echo "python venv: made $VENV ($PINS)"
