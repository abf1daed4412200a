#!/usr/bin/env python3
"""The critical rate of the sampled loop (docs/digital-control.md, issue 22):
the bound of dualarm::sampled_stability (the critical_rate example) against
the measured lowest rate that tracks, found by bisection on controller.rate
with `dualarm run` (tracks = the run completes with each max error within 2x
the continuous-time run's, as in the doc), and the lowest rate at which the
run completes (the loop is stable; with a measurement delay or the exact model
a stable run can still miss the 2x, so that column is the one the bound
predicts there). Usage:
    scripts/studies/critical_rate.py BIN EXAMPLE OUT_DIR [bound|designs]
BIN the release dualarm, EXAMPLE the release critical_rate example."""
import json, os, subprocess, sys

BIN, EXAMPLE = sys.argv[1], sys.argv[2]
OUT = sys.argv[3] if len(sys.argv) > 3 else "runs/critical-rate"
SECTION = sys.argv[4] if len(sys.argv) > 4 else "bound"
os.makedirs(OUT, exist_ok=True)
n = [0]


def run(sets):
    n[0] += 1
    d = os.path.join(OUT, f"run{n[0]}")
    p = subprocess.run([BIN, "run", "--no-plots", "--force", "--out", d] + [a for s in sets for a in ("--set", s)], capture_output=True, text=True)
    if p.returncode == 2:
        raise SystemExit(f"invalid: {sets}: {p.stderr}")
    return json.load(open(os.path.join(d, "summary.json")))


def tracks(sm, ref):
    if sm.get("status") != "ok":
        return False
    e = sm["max_abs_error"]
    return all(e[k] is not None and e[k] <= 2.0 * ref[k] for k in ("x", "y", "theta"))


def predicted(sets):
    out = subprocess.run([EXAMPLE] + [a for s in sets for a in ("--set", s)], capture_output=True, text=True, check=True).stdout.split()
    return float(out[1]), float(out[3])


def lowest_rate(base, lo, hi, completes=False):
    """Bisection to 1 Hz between a rate that fails (lo) and one that tracks (hi);
    with completes, one at which the run ends early and one at which it completes."""
    ref = run([s for s in base if not s.startswith("sensors.")])["max_abs_error"]
    if completes:
        ok = lambda r: run(base + [f"controller.rate={r}"]).get("status") == "ok"
    else:
        ok = lambda r: tracks(run(base + [f"controller.rate={r}"]), ref)
    while ok(lo):
        lo = max(1, lo // 2)
        if lo == 1:
            return 1, None
    while not ok(hi):
        hi *= 2
        if hi > 20000:
            return None, hi
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if ok(mid):
            hi = mid
        else:
            lo = mid
    return hi, lo


SETTINGS = [
    ("paper, Ŵ(0) = 6 (the reference)", []),
    ("paper, Ŵ(0) = 0", ["controller.rbf.w0=0"]),
    ("paper-no-nn", ["controller.kind=paper-no-nn"]),
    ("eq14", ["controller.kind=eq14"]),
    ("paper, split variant", ["controller.variant=split"]),
    ("paper, Ŵ(0) = 0, deviation 0", ["controller.rbf.w0=0", "model.deviation=0"]),
    ("paper, Ŵ(0) = 0, deviation 0, K_s = 60", ["controller.rbf.w0=0", "model.deviation=0", "controller.gains.ks=[60,60,60,60,60,60]"]),
    ("paper, K_s = 60", ["controller.gains.ks=[60,60,60,60,60,60]"]),
    ("paper, Λ = 175", ["controller.gains.lambda=[175,175,175]"]),
    ("paper, Λ = 700", ["controller.gains.lambda=[700,700,700]"]),
    ("paper, deviation 1", ["model.deviation=1"]),
    ("computed-torque", ["controller.kind=computed-torque"]),
    ("paper, Ŵ(0) = 0, deviation 0, delay 1 sample", ["controller.rbf.w0=0", "model.deviation=0", "sensors.delay=1"]),
]

if SECTION == "bound":
    print("| setting | Λ/2 Hz | predicted Hz (at t s) | lowest that tracks / highest that does not Hz | predicted / tracks | lowest that completes / highest that fails Hz | predicted / completes | command at the lowest rate that completes |")
    print("|---|---|---|---|---|---|---|---|")
    for label, sets in SETTINGS:
        lam = 350.0
        for s in sets:
            if s.startswith("controller.gains.lambda"):
                lam = float(s.split("[")[1].split(",")[0])
        p, at = predicted(sets)
        guess = int(p)
        hi, lo = lowest_rate(sets, max(1, int(guess * 0.8)), int(guess * 1.2) + 1)
        chi, clo = lowest_rate(sets, max(1, int(guess * 0.8)), int(guess * 1.2) + 1, completes=True)
        tracks_cell = f"{hi} / {lo}" if hi else f"none up to {lo}"
        ratio = f"{p / hi:.3f}" if hi else "—"
        cratio = f"{p / chi:.3f}" if chi else "—"
        cmd = "dualarm run " + " ".join(f"--set {s}" for s in sets + [f"controller.rate={chi}"])
        print(f"| {label} | {lam / 2:.1f} | {p:.1f} (at {at:.2f}) | {tracks_cell} | {ratio} | {chi} / {clo} | {cratio} | `{cmd}` |")

if SECTION == "designs":
    KINDS = [("paper, Ŵ(0) = 6", []), ("paper, Ŵ(0) = 0", ["controller.rbf.w0=0"]), ("paper-no-nn", ["controller.kind=paper-no-nn"]), ("eq14", ["controller.kind=eq14"])]
    print("| controller | design | errors at 100 Hz, max e_x / e_y mm | at 50 Hz | lowest rate that tracks / highest that fails Hz | command at 50 Hz |")
    print("|---|---|---|---|---|---|")
    for label, sets in KINDS:
        ref = run(sets)["max_abs_error"]
        for design in ("euler", "implicit"):
            d = sets + ([] if design == "euler" else ["controller.discretization=implicit"])
            cells = []
            for r in (100, 50):
                sm = run(d + [f"controller.rate={r}"])
                e = sm.get("max_abs_error") or {}
                mark = "tracks" if tracks(sm, ref) else sm["status"] if sm["status"] != "ok" else "ok, > 2x"
                cells.append(f"{e.get('x', 0) * 1e3:.3g} / {e.get('y', 0) * 1e3:.3g} ({mark})")
            hi, lo = lowest_rate(d, 20, 400)
            cmd = "dualarm run " + " ".join(f"--set {s}" for s in d + ["controller.rate=50"])
            print(f"| {label} | {design} | {cells[0]} | {cells[1]} | {hi} / {lo} | `{cmd}` |")
