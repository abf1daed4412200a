#!/usr/bin/env python3
"""The holding maps of docs/holding.md from `dualarm sweep` results.csv files.

Usage: scripts/holding_map.py [--rows KEY] [--cols KEY] [--fold KEY] [--by KEY]... RESULTS_CSV...

The axes are the grid keys of the CSV (its columns between `run` and
`status`); several CSVs with the same axes are read as one map (e.g. one
sweep per model deviation, each with its own nominal object). The law axis
is `controller.squeeze`; a cell is one combination of every other axis.

Prints one table per combination of the remaining axes (the blocks, e.g.
variant and W(0)), one row per value of --rows (default: the friction
coefficient) and one column per value of --cols (default: the model
deviation). Without --fold, each entry lists the laws that held the object
(o = off, a = auto, O = optimal) and the worst wrench-cone ratio of the
optimal run. With --fold KEY, each entry gives, per law, in how many of
KEY's values it held (e.g. `a2 O5`; `-` when none).

Then: how many cells each law holds (overall and per value of each --by
key), where optimal alone holds and its price there (largest asked internal
force N'F^d and largest joint torque), the ratio to auto's where both hold,
the cells where optimal drops, and the error of optimal's internal-force
prediction over its held runs.
"""
import argparse
import csv
import sys
from collections import defaultdict

LAW = "controller.squeeze"
MARK = {"off": "o", "auto": "a", "optimal": "O"}


def read_rows(paths):
    """The rows of every CSV and their axes (the grid keys); the axes must agree."""
    axes, rows = None, []
    for path in paths:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            cols = reader.fieldnames or []
            if "run" not in cols or "status" not in cols:
                sys.exit(f"{path}: not a sweep results.csv (no run/status columns)")
            these = cols[cols.index("run") + 1 : cols.index("status")]
            if axes is None:
                axes = these
            elif these != axes:
                sys.exit(f"{path}: grid keys {these} differ from the first file's {axes}")
            rows.extend(reader)
    return axes, rows


def read(paths):
    """`read_rows`, for a map: the CSVs must have the squeeze law as an axis."""
    axes, rows = read_rows(paths)
    if LAW not in axes:
        sys.exit(f"the CSVs have no {LAW} axis")
    return axes, rows


def number_or_text(v):
    try:
        return (0, float(v), v)
    except ValueError:
        return (1, 0.0, v)


def values(cells, axes, key):
    i = axes.index(key)
    return sorted({k[i] for k in cells}, key=number_or_text)


def held(r):
    return r["status"] == "ok"


def cone(r):
    return max(float(r["max_cone_ratio1"]), float(r["max_cone_ratio2"]))


def ratio(v):
    """A cone ratio as the doc's tables print it (∞: a pad carried no load at some sample)."""
    return "∞" if v == float("inf") else f"{v:.2f}"


def torque(r):
    return float(r.get("max_abs_torque", r.get("max_tau")))


def median(v):
    return sorted(v)[len(v) // 2]


def span(v, fmt):
    return f"{min(v):{fmt}}-{max(v):{fmt}} (median {median(v):{fmt}})"


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("csv", nargs="+")
    p.add_argument("--rows", default="plant.friction.friction")
    p.add_argument("--cols", default="model.deviation")
    p.add_argument("--fold", default=None, help="an axis counted inside each entry")
    p.add_argument("--by", action="append", default=[], help="also count the cells held per value of this axis")
    a = p.parse_args(argv)
    axes, rows = read(a.csv)
    cell_axes = [k for k in axes if k != LAW]
    for k in [a.rows, a.cols] + ([a.fold] if a.fold else []) + a.by:
        if k not in cell_axes:
            sys.exit(f"{k}: not an axis of the map (axes: {', '.join(cell_axes)})")
    cells = defaultdict(dict)
    for r in rows:
        cells[tuple(r[k] for k in cell_axes)][r[LAW]] = r
    laws = sorted({r[LAW] for r in rows}, key=lambda l: (list(MARK).index(l) if l in MARK else len(MARK), l))
    mark = {l: MARK.get(l, l) for l in laws}
    at = {k: i for i, k in enumerate(cell_axes)}
    blocks_axes = [k for k in cell_axes if k not in (a.rows, a.cols, a.fold)]
    block_values = sorted({tuple(c[at[k]] for k in blocks_axes) for c in cells}, key=lambda b: [number_or_text(v) for v in b])
    rvals, cvals = values(cells, cell_axes, a.rows), values(cells, cell_axes, a.cols)
    fvals = values(cells, cell_axes, a.fold) if a.fold else [None]

    def cell(b, rv, cv, fv):
        k = [None] * len(cell_axes)
        for key, v in zip(blocks_axes, b):
            k[at[key]] = v
        k[at[a.rows]], k[at[a.cols]] = rv, cv
        if a.fold:
            k[at[a.fold]] = fv
        return cells.get(tuple(k))

    for b in block_values:
        title = ", ".join(f"{k} = {v}" for k, v in zip(blocks_axes, b)) or "all"
        if a.fold:
            what = f"per law, in how many of the {len(fvals)} values of {a.fold} it holds"
        else:
            what = "laws that hold (o off, a auto, O optimal) / worst cone ratio of optimal"
        print(f"\n{title}: {what}")
        print(f"| {a.rows} \\ {a.cols} | " + " | ".join(cvals) + " |")
        print("|---" * (len(cvals) + 1) + "|")
        for rv in rvals:
            out = []
            for cv in cvals:
                cs = [c for c in (cell(b, rv, cv, fv) for fv in fvals) if c is not None]
                if not cs:
                    out.append("")
                elif a.fold:
                    n = {l: sum(1 for c in cs if l in c and held(c[l])) for l in laws}
                    out.append(" ".join(f"{mark[l]}{n[l]}" for l in laws if n[l]) or "-")
                else:
                    c = cs[0]
                    h = "".join(mark[l] for l in laws if l in c and held(c[l])) or "-"
                    out.append(f"{h} / {ratio(cone(c['optimal']))}" if "optimal" in c else h)
            print(f"| {rv} | " + " | ".join(out) + " |")

    total = len(cells)
    print(f"\ncells: {total}")
    for l in laws:
        n = sum(1 for c in cells.values() if l in c and held(c[l]))
        print(f"{l}: holds in {n} of {total}")
    for key in a.by:
        print(f"per {key}:")
        for v in values(cells, cell_axes, key):
            sub = [c for k, c in cells.items() if k[at[key]] == v]
            counts = ", ".join(f"{l} {sum(1 for c in sub if l in c and held(c[l]))}" for l in laws)
            ok = [c["optimal"] for c in sub if "optimal" in c and held(c["optimal"])]
            price = f"; held optimal runs: max N'F^d median {median([float(r['max_internal_force_d']) for r in ok]):.1f} N, max |tau| median {median([torque(r) for r in ok]):.1f} N m" if ok else ""
            print(f"  {key} = {v}: {len(sub)} cells; {counts}{price}")
    if "optimal" not in laws:
        return
    others = [l for l in laws if l != "optimal"]
    opt = {k: c for k, c in cells.items() if "optimal" in c}
    only = [c for c in opt.values() if held(c["optimal"]) and not any(l in c and held(c[l]) for l in others)]
    print(f"optimal alone holds in {len(only)} cells")
    if only:
        f = [float(c["optimal"]["max_internal_force_d"]) for c in only]
        t = [torque(c["optimal"]) for c in only]
        print(f"  there: max N'F^d {span(f, '.1f')} N, max |tau| {span(t, '.1f')} N m")
    both = [c for c in opt.values() if "auto" in c and held(c["optimal"]) and held(c["auto"])]
    if both:
        fr = [float(c["optimal"]["max_internal_force_d"]) / float(c["auto"]["max_internal_force_d"]) for c in both]
        tr = [torque(c["optimal"]) / torque(c["auto"]) for c in both]
        print(f"where both auto and optimal hold ({len(both)} cells): optimal/auto max N'F^d {min(fr):.3f}-{max(fr):.3f}, max |tau| {min(tr):.3f}-{max(tr):.3f}")
    lost = [(k, c) for k, c in opt.items() if not held(c["optimal"]) and any(l in c and held(c[l]) for l in others)]
    print(f"another law holds where optimal drops: {len(lost)} cells")
    for k, c in sorted(opt.items(), key=lambda kc: [number_or_text(v) for v in kc[0]]):
        r = c["optimal"]
        if not held(r):
            where = ", ".join(f"{key} {v}" for key, v in zip(cell_axes, k))
            print(f"optimal drops: {where}: {r.get('error', r.get('reason'))}, infeasible steps {r['squeeze_infeasible_steps']}")
    heldopt = [c["optimal"] for c in opt.values() if held(c["optimal"])]
    infeasible = sum(1 for r in (c["optimal"] for c in opt.values()) if float(r["squeeze_infeasible_steps"]) > 0)
    print(f"optimal runs with an infeasible step: {infeasible} of {len(opt)}")
    if heldopt:
        pe = [float(r["internal_force_prediction_error_rms"]) for r in heldopt]
        pm = [float(r["internal_force_prediction_error_max"]) for r in heldopt]
        print(f"optimal, held runs: N'(F - F^) rms {span(pe, '.2f')} N, max {min(pm):.1f}-{max(pm):.1f} N")


if __name__ == "__main__":
    main(sys.argv[1:])
