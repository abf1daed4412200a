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
