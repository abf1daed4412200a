#!/usr/bin/env python3
"""The runs of docs/payload.md (issue 22): every number comes from these
`dualarm run` commands (release build). Usage:
    scripts/studies/payload.py BIN OUT_DIR SECTION
SECTION: main, w0, khz, hold, excitation, structural, tracking (or all).
Prints markdown tables with the command of each row."""
import csv, json, math, os, subprocess, sys

BIN = sys.argv[1] if len(sys.argv) > 1 else "target/release/dualarm"
OUT = sys.argv[2] if len(sys.argv) > 2 else "runs/payload"
SECTION = sys.argv[3] if len(sys.argv) > 3 else "all"
os.makedirs(OUT, exist_ok=True)
count = [0]
LAWS = ["paper", "composite", "memory", "drem"]
MASSES = [0.5, 1.0, 1.5, 2.0, 3.0]
J_PER_KG = (0.5 * 0.5 + 0.5 * 0.5) / 12.0


def run(sets):
    count[0] += 1
    d = os.path.join(OUT, f"run{count[0]}")
    cmd = [BIN, "run", "--no-plots", "--force", "--out", d] + [a for s in sets for a in ("--set", s)]
    p = subprocess.run(cmd, capture_output=True, text=True)
    shown = "dualarm run " + " ".join(f"--set {s}" for s in sets)
    if p.returncode == 2:
        raise SystemExit(f"invalid: {shown}\n{p.stderr}")
    sm = json.load(open(os.path.join(d, "summary.json")))
    rows = []
    with open(os.path.join(d, "timeseries.csv")) as f:
        for r in csv.DictReader(f):
            rows.append({k: float(r[k]) for k in ("t", "m_hat", "j_hat", "e_x", "e_y", "e_theta", "excitation")})
    return sm, rows, shown


def nominal(d):
    return [f"model.object.mass={1.0 / (1.0 + d)!r}", f"model.object.inertia={J_PER_KG / (1.0 + d)!r}"]


def payload(m):
    return [f"object.mass={m}"]


def fmt(v, spec=".3g"):
    return "-" if v is None or (isinstance(v, float) and (math.isnan(v) or math.isinf(v))) else format(v, spec)


def settle(rows, key, truth, band):
    """The time after which |key - truth| <= band * truth for good (None: never)."""
    last_out = None
    for r in rows:
        if abs(r[key] - truth) > band * truth:
            last_out = r["t"]
    if last_out is None:
        return 0.0
    return None if last_out >= rows[-1]["t"] else last_out


def at(rows, t):
    return min(rows, key=lambda r: abs(r["t"] - t))


def law_sets(law):
    return [] if law == "paper" else [f"controller.object_law={law}"]


def max_err(sm):
    e = sm.get("max_abs_error") or {}
    return [e.get(k) for k in ("x", "y", "theta")]


def table_payload(base, d, title, masses=MASSES, laws=LAWS):
    print(f"\n### {title}\n")
    print("| law | M kg | M^ at 0.5 / 1 / 2 s, end | final M^ error | time to ±5 % s | final J^ error | max e_x / e_y mm, e_theta mrad | vs paper's law | command |")
    print("|---|---|---|---|---|---|---|---|---|")
    for m in masses:
        ref = None
        for law in laws:
            sets = base + nominal(d) + payload(m) + law_sets(law)
            sm, rows, shown = run(sets)
            j = m * J_PER_KG
            end = rows[-1]
            em, ej = (end["m_hat"] - m) / m, (end["j_hat"] - j) / j
            e = max_err(sm)
            if law == "paper":
                ref = e
            ratio = max(a / b for a, b in zip(e, ref) if a is not None and b) if ref and all(e) else None
            ms = " / ".join(fmt(at(rows, t)["m_hat"]) for t in (0.5, 1.0, 2.0)) + f", {fmt(end['m_hat'])}"
            ts = settle(rows, "m_hat", m, 0.05)
            print(f"| {law} | {m} | {ms} | {em:+.1%} | {fmt(ts, '.2f') if ts is not None else 'never'} | {ej:+.1%} | "
                  f"{fmt(e[0] * 1e3)} / {fmt(e[1] * 1e3)}, {fmt(e[2] * 1e3)} | {fmt(ratio, '.2f')}× | `{shown}` |")


if SECTION in ("all", "main"):
    # the paper's settings (deviation 0.3, W(0) = 6, continuous) with the controller's nominal object 1 kg/1.3
    table_payload([], 0.3, "Main table: deviation 0.3, Ŵ(0) = 6, continuous, arms identified by one scale each (the default)")
    table_payload(["model.deviation=0"], 0.0, "Arms exact (deviation 0), nominal object 1 kg, Ŵ(0) = 6")

if SECTION in ("all", "w0"):
    table_payload(["controller.rbf.w0=0"], 0.3, "Ŵ(0) = 0, deviation 0.3")

KHZ = ["controller.rate=1000", "sensors.encoder_counts=131072", "sensors.velocity=filtered", "sensors.velocity_cutoff=30", "sensors.pose=kinematics"]
if SECTION in ("all", "khz"):
    table_payload(KHZ, 0.3, "1 kHz, 2^17-count encoders, 30 Hz velocity filter, pose from the encoders")

if SECTION in ("all", "hold"):
    print("\n### 60 s hold with q noise 1e-3 rad (1 kHz, filtered 50 Hz, pose from kinematics, Ŵ(0) = 0)\n")
    print("| law | M^ at 2.06 s | M^ at 62.06 s | drift | J^ at 2.06 / 62.06 s | hold error mm | command |")
    print("|---|---|---|---|---|---|---|")
    hold = ["controller.rate=1000", "sim.duration=62.05902", "sim.seed=1", "sensors.q_noise=1e-3", "sensors.velocity=filtered",
            "sensors.velocity_cutoff=50", "sensors.pose=kinematics", "controller.rbf.w0=0"]
    extra = [s for s in sys.argv[4:]]
    for law in LAWS:
        sm, rows, shown = run(hold + law_sets(law) + (extra if law != "paper" else []))
        a, b = at(rows, 2.05902), rows[-1]
        tail = [r for r in rows if r["t"] > 2.5]
        he = max(max(abs(r["e_x"]), abs(r["e_y"])) for r in tail) if tail else float("nan")
        drift = (b["m_hat"] - a["m_hat"]) / a["m_hat"]
        print(f"| {law} | {fmt(a['m_hat'])} | {fmt(b['m_hat'])} | {drift:+.2%} | {fmt(a['j_hat'])} / {fmt(b['j_hat'])} | {fmt(he * 1e3)} | `{shown}` |")

if SECTION in ("all", "structural"):
    print("\n### What the arms' identification can and cannot do (deviation 0.3, 2 kg, composite)\n")
    print("| arms identified | nominal link 3 | final M^ error | final J^ error | final certificate | command |")
    print("|---|---|---|---|---|---|")
    link3 = ["model.arms.left.masses=[1.1538461538461537,0.923076923076923,1.0]", "model.arms.left.inertias=[0.09615384615384615,0.04923076923076923,0.03]",
             "model.arms.right.masses=[1.1538461538461537,0.923076923076923,1.0]", "model.arms.right.inertias=[0.09615384615384615,0.04923076923076923,0.03]"]
    for arms in ("nominal", "scale", "proximal", "all"):
        for known, extra in (("/1.3", []), ("exact", link3)):
            sets = nominal(0.3) + payload(2.0) + ["controller.object_law=composite", f"controller.identification.arms={arms}"] + extra
            sm, rows, shown = run(sets)
            end = rows[-1]
            print(f"| {arms} | {known} | {(end['m_hat'] - 2) / 2:+.1%} | {(end['j_hat'] - 2 * J_PER_KG) / (2 * J_PER_KG):+.1%} | {fmt(end['excitation'])} | `{shown}` |")

if SECTION in ("all", "pads"):
    print("\n### Pad plant, optimal squeeze with 30 N least normal force (deviation 0.3, Ŵ(0) = 6)\n")
    print("| law | M kg | status | dropped at s | final M^ | min f1 / f2 N | max e_x mm | command |")
    print("|---|---|---|---|---|---|---|---|")
    pads = ["plant.kind=friction", "controller.squeeze=optimal", "controller.min_normal_force=30"]
    for m in MASSES:
        for law in LAWS:
            sm, rows, shown = run(pads + nominal(0.3) + payload(m) + law_sets(law))
            f = sm.get("min_normal_force") or {}
            print(f"| {law} | {m} | {sm['status']} | {fmt(sm.get('dropped_at'))} | {fmt(rows[-1]['m_hat'])} | "
                  f"{fmt(f.get('f1'))} / {fmt(f.get('f2'))} | {fmt((sm.get('max_abs_error') or {}).get('x', float('nan')) * 1e3)} | `{shown}` |")
