#!/usr/bin/env python3
"""Our simulator against MuJoCo on the same machine, under the same load.

Runs, interleaved round by round so both see the same load:

* ours: the Python package (`import dualarm`, when built into this
  environment: `maturin develop --release -m crates/dualarm-py/Cargo.toml`)
  in this process with the samples kept in memory, else `dualarm run
  --no-plots`, whose time includes writing the CSV rows; on the reference scenario (rigid grasp,
  the paper's controller at every RK4 stage, 1 ms) and on the pad plant's
  reference (plant.kind = "friction", controller.squeeze = "auto") with RK4 at
  1e-4 s, with ROS2 at 5e-4 s and with ROSW (sim.integrator = "rosw": its
  sub-steps chosen by its error estimate), every run recorded once per millisecond
  (sim.record_every); the time is the run's own simulation time
  (summary.json's wall_time_s: the stepping loop with the samples kept, not
  the process start or the CSV writing);
* MuJoCo (its Python wheel) stepping the same 9-DoF chain, plant only (no
  controller), in this process: the rigid grasp as two welds with RK4 at 1 ms,
  and the pads as two boxes in frictional contact with the object box (up to
  8 contact points), implicitfast at 1 ms, the arms held by position servos
  (without gravity, so that the contacts last the whole run).

The rigid grasp's MJCF is `dualarm export mjcf` when the binary has that
subcommand, else the minimal model written below; the pads' is always the
minimal model (same links, masses, inertias, bases, object
and start pose; the pads as boxes). Prints a table of medians per simulated
second and the ratios, with the load average. Usage:

    target/py-venv/bin/python bench/mujoco_compare.py [--rounds 5] [--dualarm target/release/dualarm]

(target/py-venv is made by scripts/setup/30-python.sh; cargo build --release first.)
"""

import argparse
import json
import os
import statistics
import subprocess
import tempfile
import time

import mujoco

try:  # the Python package (crates/dualarm-py, `maturin develop`): ours in this process
    import dualarm as pkg
except ImportError:
    pkg = None

# the reference joint angles at the start pose z = (0.54, 1.4, 0) (tests/rigid_plant.rs)
Q0 = [2.96972, -2.40377, -0.56594, 0.17187, 2.40377, 0.56594]
LINKS = [(1.0, 1.5), (0.8, 1.2), (0.6, 1.0)]


def arm_xml(name, base, pad):
    """One 3-link arm as nested bodies with hinges about z, uniform rods."""
    out, close = [], []
    for k, (length, mass) in enumerate(LINKS):
        pos = f"{base[0]} {base[1]} 0" if k == 0 else f"{LINKS[k - 1][0]} 0 0"
        izz = mass * length * length / 12.0
        out.append(f'<body name="{name}{k}" pos="{pos}">'
                   f'<joint name="{name}q{k}" type="hinge" axis="0 0 1"/>'
                   f'<inertial pos="{length / 2} 0 0" mass="{mass}" diaginertia="1e-6 {izz} {izz}"/>'
                   f'<geom type="capsule" fromto="0 0 0 {length} 0 0" size="0.02" contype="0" conaffinity="0"/>')
        close.append("</body>")
    out.append(f'<site name="{name}tip" pos="{LINKS[-1][0]} 0 0"/>')
    if pad:
        # a pad 10 cm wide (across the link), 1 cm thick, pressed 0.5 mm into the face
        out.append(f'<geom type="box" pos="{LINKS[-1][0] - 0.0045} 0 0" size="0.005 0.05 0.05" '
                   f'friction="1 0.005 0.0001" contype="1" conaffinity="0"/>')
    return "".join(out) + "".join(close)


def handwritten_mjcf(pad):
    izz = 1.0 * (0.5 ** 2 + 0.5 ** 2) / 12.0
    obj = ('<body name="object"><joint name="ox" type="slide" axis="1 0 0"/><joint name="oy" type="slide" axis="0 1 0"/>'
           '<joint name="oth" type="hinge" axis="0 0 1"/>'
           f'<inertial pos="0 0 0" mass="1" diaginertia="{izz} {izz} {izz}"/>'
           '<geom type="box" size="0.25 0.25 0.05" friction="1 0.005 0.0001" contype="0" conaffinity="1"/>'
           '<site name="faceL" pos="-0.25 0 0"/><site name="faceR" pos="0.25 0 0" euler="0 0 180"/></body>')
    if pad:
        # no gravity: the servos keep the pads pressed, so the contacts last the whole run
        option = '<option timestep="0.001" integrator="implicitfast" gravity="0 0 0"/>'
        extra = "<actuator>" + "".join(
            f'<position joint="{a}q{k}" kp="2000"/>' for a in ("L", "R") for k in range(3)) + "</actuator>"
    else:
        option = '<option timestep="0.001" integrator="RK4" gravity="0 -9.8 0"/>'
        extra = '<equality><weld site1="Ltip" site2="faceL"/><weld site1="Rtip" site2="faceR"/></equality>'
    key = " ".join(str(q) for q in Q0) + " 0.54 1.4 0"
    return (f'<mujoco model="dualarm">{option}<worldbody>{arm_xml("L", (0.0, 0.8), pad)}'
            f'{arm_xml("R", (1.08, 0.8), pad)}{obj}</worldbody>{extra}'
            f'<keyframe><key name="start" qpos="{key}"{" ctrl=%s" % chr(34) + " ".join(map(str, Q0)) + chr(34) if pad else ""}/></keyframe></mujoco>')


def exported_mjcf(dualarm, sets):
    """`dualarm export mjcf` if this binary has it, else None."""
    try:
        r = subprocess.run([dualarm, "export", "mjcf", *sum((["--set", s] for s in sets), [])],
                           capture_output=True, text=True, timeout=60)
    except OSError:
        return None
    return r.stdout if r.returncode == 0 and "<mujoco" in r.stdout else None


def mujoco_model(dualarm, pad):
    # the pads always from the minimal model: the export's arms have no
    # actuators, so its object slips out within milliseconds and the contacts
    # (the cost being compared) vanish
    xml = None if pad else exported_mjcf(dualarm, [])
    source = "dualarm export mjcf"
    if xml is None:
        xml, source = handwritten_mjcf(pad), "hand-written minimal MJCF (bench/mujoco_compare.py)"
    m = mujoco.MjModel.from_xml_string(xml)
    return m, source


def time_mujoco(m, seconds):
    d = mujoco.MjData(m)
    if m.nkey > 0:
        mujoco.mj_resetDataKeyframe(m, d, 0)
    chunks = int(round(seconds / m.opt.timestep)) // 100
    ncon = 0
    t0 = time.perf_counter()
    for _ in range(chunks):
        mujoco.mj_step(m, d, nstep=100)
        ncon += d.ncon
    elapsed = time.perf_counter() - t0
    return elapsed / seconds, ncon / chunks


def literal(v):
    """A `--set` value as the Python package takes it (a TOML literal, else a string)."""
    for conv in (int, float):
        try:
            return conv(v)
        except ValueError:
            pass
    return v.strip('"')


def time_ours(dualarm, sets, tmp):
    if pkg is not None:
        # in this process, as MuJoCo: the run's samples kept in memory, no CSV
        sc = pkg.Scenario()
        for kv in sets:
            k, v = kv.split("=", 1)
            sc = sc.set(k, literal(v))
        return pkg.run(sc).summary["wall_time_s"] / 3.0
    out = tempfile.mkdtemp(dir=tmp)
    os.rmdir(out)  # `dualarm run --out` makes the folder and refuses one in use
    args = [dualarm, "run", "--no-plots", "--out", out, *sum((["--set", s] for s in sets), [])]
    subprocess.run(args, check=True, capture_output=True)
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    return s["wall_time_s"] / 3.0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--dualarm", default="target/release/dualarm")
    a = ap.parse_args()
    rigid, src_r = mujoco_model(a.dualarm, pad=False)
    pads, src_p = mujoco_model(a.dualarm, pad=True)
    pad = ["plant.kind=friction", "controller.squeeze=auto"]
    ours_cases = {
        "ours: reference (rigid, controller at every stage), RK4 1 ms": [],
        # the pads recorded once per ms, as the rigid run (at every step, 1e-4 s,
        # writing the CSV rows would cost more than simulating them)
        "ours: pad plant, squeeze=auto, RK4 1e-4 s": pad + ["sim.dt=1e-4", "sim.record_every=10"],
        "ours: pad plant, squeeze=auto, ROS2 5e-4 s": pad + ["sim.dt=5e-4", "sim.integrator=\"ros2\"", "sim.record_every=2"],
        "ours: pad plant, squeeze=auto, ROSW (error-controlled), samples 1 ms": pad + ["sim.integrator=\"rosw\""],
    }
    times = {k: [] for k in ours_cases}
    times["mujoco: rigid (2 welds), RK4 1 ms, plant only"] = []
    times["mujoco: pads (box contacts), implicitfast 1 ms, plant only"] = []
    ncon = []
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(a.rounds):
            for name, sets in ours_cases.items():
                times[name].append(time_ours(a.dualarm, sets, tmp))
            times["mujoco: rigid (2 welds), RK4 1 ms, plant only"].append(time_mujoco(rigid, 3.0)[0])
            t, n = time_mujoco(pads, 3.0)
            times["mujoco: pads (box contacts), implicitfast 1 ms, plant only"].append(t)
            ncon.append(n)
    print(f"machine: {os.cpu_count()} cores; load average {os.getloadavg()}; MuJoCo {mujoco.__version__}")
    how = "the Python package, in this process, samples kept in memory" if pkg else f"{a.dualarm} run (CSV written as it runs)"
    print(f"ours: {how}")
    print(f"MJCF: rigid from {src_r}; pads from {src_p} ({statistics.median(ncon):.1f} contact points on average)")
    print(f"{'case':66} {'s per simulated s':>18} {'x real time':>12}")
    med = {k: statistics.median(v) for k, v in times.items()}
    for k, v in med.items():
        print(f"{k:66} {v:18.3e} {1.0 / v:12.0f}")
    mr = med["mujoco: rigid (2 welds), RK4 1 ms, plant only"]
    mp = med["mujoco: pads (box contacts), implicitfast 1 ms, plant only"]
    keys = list(ours_cases)
    print(f"ratio MuJoCo rigid / ours reference: {mr / med[keys[0]]:.1f}x")
    print(f"ratio MuJoCo pads / ours pad RK4: {mp / med[keys[1]]:.2f}x; / ours pad ROS2: {mp / med[keys[2]]:.2f}x; / ours pad ROSW: {mp / med[keys[3]]:.2f}x")


if __name__ == "__main__":
    main()
