"""Random calls into every entry point that takes a user's value (hypothesis):
each ends with a result or a Python exception of the documented kinds
(ValueError and its ScenarioError, TypeError, KeyError, SimulationError,
OSError), never a crash, a panic (pyo3's PanicException is a BaseException)
or a hang. DUALARM_PY_FUZZ_EXAMPLES sets the examples per test (default 200
in the test suite; the closing note's figure used 25000 per test)."""

import math
import os

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import dualarm

EXAMPLES = int(os.environ.get("DUALARM_PY_FUZZ_EXAMPLES", "200"))
ALLOWED = (ValueError, TypeError, KeyError, OverflowError, dualarm.SimulationError, OSError)
SETTINGS = settings(max_examples=EXAMPLES, deadline=None, database=None, suppress_health_check=list(HealthCheck))

KEYS = [
    "name", "sim.duration", "sim.dt", "sim.record_every", "sim.integrator", "sim.seed", "sim.initial_offset",
    "controller.kind", "controller.rate", "controller.squeeze", "controller.rbf.nodes", "controller.rbf.w0",
    "controller.gains.ks", "controller.gains.lambda", "controller.adaptation", "model.deviation", "object.mass",
    "object.inertia", "arms.left.links[1].mass", "arms.left.elbow", "plant.kind", "plant.friction",
    "sensors", "sensors.velocity", "sensors.encoder_counts", "actuators.torque_limit", "trajectory.end",
    "trajectory.duration", "object", "sim", "", ".", "a.b.c", "arms.left.links[99].mass",
]

floats = st.floats(allow_nan=True, allow_infinity=True) | st.sampled_from([0.0, -0.0, 1e-320, 1e308, -1.0, 0.5])
scalars = floats | st.integers(min_value=-(2**70), max_value=2**70) | st.booleans() | st.text(max_size=20)
values = st.recursive(scalars, lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=8), inner, max_size=3), max_leaves=12)
vectors = st.lists(floats, min_size=0, max_size=8) | st.builds(lambda n: np.full(n, np.nan), st.integers(0, 8))


def call(f, *args, **kwargs):
    try:
        return f(*args, **kwargs)
    except ALLOWED:
        return None


@SETTINGS
@given(key=st.sampled_from(KEYS) | st.text(max_size=30), value=values)
def test_scenario_set_and_check(key, value):
    s = dualarm.Scenario()
    if call(s.set, key, value) is not None:
        call(s.check)
        call(s.to_toml)


@SETTINGS
@given(text=st.text(max_size=200))
def test_scenario_from_toml(text):
    s = call(dualarm.Scenario.from_toml, text)
    if s is not None:
        call(s.check)


CONTROLLER = dualarm.Controller(dualarm.Scenario().set("controller.rate", 1000))
_OBS = dualarm.Sim(dualarm.Scenario().set("controller.rate", 1000)).reset()
START = (_OBS["q"], _OBS["qdot"], _OBS["z"], _OBS["zdot"])
# the state at t = 0, put back after each example (cheaper than reset(), which rebuilds)
START_STATE = CONTROLLER.state.copy()


@SETTINGS
@given(t=floats, q=vectors, qd=vectors, z=vectors, zd=vectors, state=vectors, sigma=vectors)
def test_controller_inputs(t, q, qd, z, zd, state, sigma):
    c = CONTROLLER
    c.state = START_STATE
    call(c.step, t, q, qd, z, zd)
    call(setattr, c, "state", state)
    call(setattr, c, "sigma0_hat", sigma)
    # whatever was refused, the controller still steps from the start state
    c.state = START_STATE
    out = c.step(0.0, *START)
    assert all(math.isfinite(v) for v in out)


SIM = dualarm.Sim(dualarm.Scenario().set("controller.rate", 1000).set("sim.duration", 0.01))


@SETTINGS
@given(taus=st.lists(vectors, min_size=1, max_size=12))
def test_sim_steps(taus):
    SIM.reset()
    for tau in taus:
        call(SIM.step, tau)
    call(SIM.result)


@SETTINGS
@given(columns=st.dictionaries(st.sampled_from(dualarm.columns() + ["nope", ""]), vectors, max_size=4))
def test_run_from_columns(columns):
    r = call(dualarm.Run.from_columns, dualarm.Scenario(), columns)
    if r is not None:
        assert r.summary is not None


@SETTINGS
@given(
    timestep=st.none() | floats,
    weld=st.none() | floats,
    impratio=st.none() | floats,
    solimp=st.none() | st.lists(floats, min_size=5, max_size=5),
)
def test_export_mjcf_options(timestep, weld, impratio, solimp):
    call(dualarm.export_mjcf, dualarm.Scenario(), timestep=timestep, weld_timeconst=weld, impratio=impratio, weld_solimp=solimp)
