#!/usr/bin/env bash
# Instructions per call of each dualarm-spatial algorithm on the Panda,
# counted by valgrind's callgrind (apt-get install valgrind): unlike times,
# the counts do not depend on the machine's load. Runs
# crates/dualarm-spatial/examples/profile.rs with 1 and 10001 calls and
# divides the difference by 10000 (the loading of the URDF cancels out).
set -euo pipefail
cd "$(dirname "$0")/.."
command -v valgrind >/dev/null || { echo "missing: valgrind (apt-get install valgrind)" >&2; exit 1; }
PY="${DUALARM_PYTHON_VENV:-$PWD/target/py-venv}/bin/python"
export DUALARM_ROBOTS="${DUALARM_ROBOTS:-$("$PY" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')/cmeel.prefix/share/example-robot-data/robots}"
cargo build -q --release -p dualarm-spatial --example profile
tmp=$(mktemp -d)
for algo in ${@:-fk rnea crba aba jacobian regressor}; do
    for calls in 1 10001; do
        valgrind --tool=callgrind --callgrind-out-file="$tmp/$algo.$calls" target/release/examples/profile "$algo" "$calls" >/dev/null 2>"$tmp/log"
    done
    one=$(grep -m1 '^summary:\|^totals:' "$tmp/$algo.1" | awk '{print $2}')
    many=$(grep -m1 '^summary:\|^totals:' "$tmp/$algo.10001" | awk '{print $2}')
    echo "$algo: $(( (many - one) / 10000 )) instructions per call"
done
rm -rf "$tmp"
