#!/usr/bin/env python3
"""Compare two runs of the same holding map (docs/holding.md, *Cells decided at rounding level*).

Usage: scripts/holding_compare.py --old RESULTS_CSV... --new RESULTS_CSV... [-v]

Each side is one map: one or more `dualarm sweep` results.csv files with the
same grid keys (e.g. one sweep per model deviation). Runs are matched by
their grid values, not by their index. Prints the runs whose status changed
(held `ok`, `dropped`, `failed`), then, over the runs with the same status,
how far the held runs' figures moved and how many drop times changed.
With -v it also lists every changed drop time.
"""
import argparse
import re
import sys

from holding_map import read_rows

FIGURES = ["max_abs_error_x", "max_abs_error_y", "max_abs_error_theta", "max_abs_torque", "max_cone_ratio1", "max_cone_ratio2"]


def load(paths):
    """The runs of one map keyed by their grid values ((key, value) pairs)."""
    axes, rows = read_rows(paths)
    return {tuple((k, row[k]) for k in axes): row for row in rows}


def drop_time(row):
    m = re.search(r"dropped at t = ([0-9.eE+-]+) s", row.get("error") or "")
    return float(m.group(1)) if m else None


def relative(a, b):
    a, b = float(a), float(b)
    if a == b or a != a or b != b:
        return 0.0
    return abs(a - b) / max(abs(a), abs(b))


def name(key):
    return ", ".join(f"{k.split('.')[-1]} {v}" for k, v in key)


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--old", nargs="+", required=True)
    p.add_argument("--new", nargs="+", required=True)
    p.add_argument("-v", action="store_true", help="list every changed drop time")
    a = p.parse_args(argv)
    old, new = load(a.old), load(a.new)
    if old.keys() != new.keys():
        sys.exit(f"the maps have different runs ({len(old)} and {len(new)}, {len(old.keys() ^ new.keys())} unmatched)")
    changed = [k for k in old if old[k]["status"] != new[k]["status"]]
    print(f"{len(old)} runs, {len(changed)} with another status")
    for k in changed:
        o, n = old[k], new[k]
        print(f"  {name(k)}: {o['status']} -> {n['status']} ({o['error'] or 'held'} -> {n['error'] or 'held'})")
    held = [k for k in old if old[k]["status"] == new[k]["status"] == "ok"]
    if held:
        moved = [max(relative(old[k][c], new[k][c]) for c in FIGURES) for k in held]
        print(f"held in both: {len(held)}; largest relative change of the max errors, torque and cone ratios {max(moved):.1e} "
              f"({sum(1 for m in moved if m > 1e-3)} runs above 1e-3, {sum(1 for m in moved if m > 1e-9)} above 1e-9)")
    dropped = [k for k in old if drop_time(old[k]) is not None and drop_time(new[k]) is not None]
    if dropped:
        moved = [(abs(drop_time(old[k]) - drop_time(new[k])), k) for k in dropped]
        later = [(d, k) for d, k in moved if d > 0]
        print(f"dropped in both: {len(dropped)}; drop time changed in {len(later)}"
              + (f", by up to {max(d for d, _ in later):.4f} s" if later else ""))
        if a.v:
            for _, k in later:
                print(f"  {name(k)}: {drop_time(old[k])} -> {drop_time(new[k])} s")


if __name__ == "__main__":
    main(sys.argv[1:])
