#!/usr/bin/env bash
# The one test command (README "Set up"): installs what the tests need when it
# is missing, then runs every test. Each file in scripts/setup/ installs or
# checks one prerequisite and exits non-zero with one line naming what is
# missing and how to get it; nothing is skipped silently. Each file in
# scripts/tests/ runs one suite that is not a cargo test (after cargo's).
set -euo pipefail
cd "$(dirname "$0")/.."
export DUALARM_ROOT="$PWD"
source scripts/target-level.sh

cat <<'SAY'
== what the tests need and what this command installs when it is missing
   needs: Rust stable (cargo), python3 >= 3.9 with venv, network access to Debian's and
   PyPI's package servers for a first run, about 7 GB of disk under target/
   installs (as root, with apt-get, quietly; no service is started or left enabled):
     chromium (the report's browser tests), slurm-wlm and munge (the Slurm test, which
     starts its own one-node cluster and stops it)
   makes: target/py-venv, a Python venv with the pins of scripts/setup/30-python.sh
   not root: the missing Debian packages are named, with the command that installs them
SAY
for setup in scripts/setup/*.sh; do
    [ -e "$setup" ] || continue
    echo "== set-up: $(basename "$setup" .sh)"
    if ! bash "$setup"; then
        echo "error: set-up step $(basename "$setup" .sh) failed (see the line above); the tests need it" >&2
        exit 1
    fi
done

echo "== cargo test --workspace"
cargo test --workspace

for suite in scripts/tests/*.sh; do
    [ -e "$suite" ] || continue
    echo "== suite: $(basename "$suite" .sh)"
    bash "$suite"
done
