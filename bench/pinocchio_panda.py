"""Pinocchio's per-call times on the Panda through its Python API, the peer of
crates/dualarm-spatial/benches/panda.rs (docs/spatial.md#speed).

usage: target/py-venv/bin/python bench/pinocchio_panda.py [ROBOTS_DIR]

Same chain (panda_link0 -> panda_hand, 7 joints, cut from panda.urdf by
crates/dualarm-spatial/tests/reference.py's prune) and the same state as the
criterion bench. Each call goes through Python and eigenpy (argument
conversion, a numpy result); the line `overhead` times pin.isNormalized(model, q),
a call with the same arguments that does no dynamics, so `call - overhead`
estimates the C++ time. Best of 7 repeats (the least disturbed by other
processes) and the median, in microseconds per call.
"""

import math
import os
import statistics
import sys
import sysconfig
import timeit

import numpy as np
import pinocchio as pin

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "crates", "dualarm-spatial", "tests"))
from reference import prune  # noqa: E402


def main():
    robots = sys.argv[1] if len(sys.argv) > 1 else os.environ.get(
        "DUALARM_ROBOTS", os.path.join(sysconfig.get_paths()["purelib"], "cmeel.prefix", "share", "example-robot-data", "robots")
    )
    text = open(os.path.join(robots, "panda_description", "urdf", "panda.urdf")).read()
    pruned = prune(text, "panda_link0", "panda_hand")[0]
    model = pin.buildModelFromXML(pruned)
    data = model.createData()
    n = model.nv
    lo, hi = model.lowerPositionLimit, model.upperPositionLimit
    q = np.array([0.5 * (lo[i] + hi[i]) + 0.1 * (hi[i] - lo[i]) * math.sin(0.37 * (i + 1)) for i in range(n)])
    v = np.array([0.4 * math.cos(0.23 * (i + 1)) for i in range(n)])
    a = np.array([0.3 * math.sin(0.41 * (i + 1)) for i in range(n)])
    tau = pin.rnea(model, data, q, v, a).copy()
    tip = model.getFrameId("panda_hand", pin.BODY)
    lwa = pin.LOCAL_WORLD_ALIGNED
    calls = {
        "overhead": lambda: pin.isNormalized(model, q),
        "rnea": lambda: pin.rnea(model, data, q, v, a),
        "crba": lambda: pin.crba(model, data, q),
        "aba": lambda: pin.aba(model, data, q, v, tau),
        "frame_jacobian": lambda: pin.computeFrameJacobian(model, data, q, tip, lwa),
        "regressor": lambda: pin.computeJointTorqueRegressor(model, data, q, v, a),
        "nonlinear_effects": lambda: pin.nonLinearEffects(model, data, q, v),
    }
    print(f"Pinocchio {pin.__version__} through Python {sys.version.split()[0]}, Panda ({n} joints); load average {os.getloadavg()[0]:.2f}")
    print(f"{'call':<20} {'best us':>9} {'median us':>10} {'best - overhead':>16}")
    best_overhead = None
    for name, f in calls.items():
        number = 20000
        times = [t / number * 1e6 for t in timeit.repeat(f, number=number, repeat=7)]
        best, median = min(times), statistics.median(times)
        if name == "overhead":
            best_overhead = best
            print(f"{name:<20} {best:>9.3f} {median:>10.3f}")
        else:
            print(f"{name:<20} {best:>9.3f} {median:>10.3f} {best - best_overhead:>16.3f}")


if __name__ == "__main__":
    main()
