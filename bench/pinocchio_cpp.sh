#!/usr/bin/env bash
# Pinocchio's C++ times on the Panda (bench/pinocchio_panda.cpp), built
# against the headers and libraries of the test venv's `pin` wheel; needs a
# C++ compiler and Eigen's headers (`apt-get install g++ libeigen3-dev`).
# The build takes several minutes (Pinocchio's templates); it is kept in
# target/bench-pinocchio/ and redone when the source changes.
set -euo pipefail
cd "$(dirname "$0")/.."
PY="${DUALARM_PYTHON_VENV:-$PWD/target/py-venv}/bin/python"
PREFIX="$("$PY" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')/cmeel.prefix"
OUT=target/bench-pinocchio
mkdir -p "$OUT"
[ -d /usr/include/eigen3 ] || { echo "missing: Eigen headers (apt-get install libeigen3-dev)" >&2; exit 1; }
if [ ! -x "$OUT/pinocchio_panda" ] || [ bench/pinocchio_panda.cpp -nt "$OUT/pinocchio_panda" ]; then
    echo "building $OUT/pinocchio_panda (several minutes) ..." >&2
    # the definitions of the wheel's CMake config (lib/cmake/pinocchio): Boost.MPL limits, and the
    # explicit instantiations for double that libpinocchio_default holds
    g++ -std=c++17 -O3 -DNDEBUG -DBOOST_MPL_LIMIT_LIST_SIZE=30 -DBOOST_MPL_LIMIT_VECTOR_SIZE=30 \
        -DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS -DBOOST_FUSION_INVOKE_MAX_ARITY=12 -DPINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION -I"$PREFIX/include" -I/usr/include/eigen3 \
        bench/pinocchio_panda.cpp -o "$OUT/pinocchio_panda" \
        -L"$PREFIX/lib" -Wl,-rpath,"$PREFIX/lib" -lpinocchio_default
fi
# the model as Pinocchio's URDF parser builds it (fixed links merged), and the bench's state
"$PY" - "$OUT/panda_model.txt" <<'PYEOF'
import math, os, sys, sysconfig
import pinocchio as pin
sys.path.insert(0, os.path.join("crates", "dualarm-spatial", "tests"))
from reference import prune
robots = os.environ.get("DUALARM_ROBOTS", os.path.join(sysconfig.get_paths()["purelib"], "cmeel.prefix", "share", "example-robot-data", "robots"))
model = pin.buildModelFromXML(prune(open(os.path.join(robots, "panda_description/urdf/panda.urdf")).read(), "panda_link0", "panda_hand")[0])
out = [str(model.nv)]
for j in range(1, model.njoints):
    jm = model.joints[j]
    axis = {"JointModelRZ": (0, 0, 1), "JointModelRX": (1, 0, 0), "JointModelRY": (0, 1, 0)}[jm.shortname()]
    M, I = model.jointPlacements[j], model.inertias[j]
    out.append(" ".join([model.names[j]] + [repr(float(x)) for x in list(axis) + list(M.rotation.reshape(-1)) + list(M.translation) + [I.mass] + list(I.lever) + list(I.inertia.reshape(-1))]))
f = model.frames[model.getFrameId("panda_hand", pin.BODY)]
out.append(" ".join(["panda_hand"] + [repr(float(x)) for x in list(f.placement.rotation.reshape(-1)) + list(f.placement.translation)]))
lo, hi, n = model.lowerPositionLimit, model.upperPositionLimit, model.nv
q = [0.5 * (lo[i] + hi[i]) + 0.1 * (hi[i] - lo[i]) * math.sin(0.37 * (i + 1)) for i in range(n)]
v = [0.4 * math.cos(0.23 * (i + 1)) for i in range(n)]
a = [0.3 * math.sin(0.41 * (i + 1)) for i in range(n)]
out.append(" ".join(repr(x) for x in q + v + a))
open(sys.argv[1], "w").write("\n".join(out) + "\n")
PYEOF
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
"$OUT/pinocchio_panda" "$OUT/panda_model.txt"
