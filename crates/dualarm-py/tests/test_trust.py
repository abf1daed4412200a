"""Issue 21's Python classes: a value nested too deep is refused (not a
crash), every numeric input is finite or a ValueError naming it, a finished
Sim raises on step, an empty column set is refused, ``out=`` of the wrong dtype
says so, and Ctrl-C stops a run within 0.2 s."""

import os
import signal
import threading
import time

import numpy as np
import pytest

import dualarm


def test_a_value_nested_30000_deep_is_refused():
    d = {}
    inner = d
    for _ in range(30000):
        inner["a"] = {}
        inner = inner["a"]
    with pytest.raises(dualarm.ScenarioError, match="nested more than 32 deep"):
        dualarm.Scenario().set("object", d)
    deep_list = []
    for _ in range(30000):
        deep_list = [deep_list]
    with pytest.raises(dualarm.ScenarioError, match="nested more than 32 deep"):
        dualarm.Scenario().set("sim.initial_offset", deep_list)


def start(scenario):
    """The measured state at t = 0 (q, qdot, z, zdot)."""
    obs = dualarm.Sim(scenario).reset()
    return obs["q"], obs["qdot"], obs["z"], obs["zdot"]


def test_controller_refuses_non_finite_inputs_naming_them():
    s = dualarm.Scenario().set("controller.rate", 1000)
    c = dualarm.Controller(s)
    q, qd, z, zd = start(s)
    with pytest.raises(ValueError, match="t = NaN"):
        c.step(float("nan"), q, qd, z, zd)
    bad = q.copy()
    bad[2] = float("inf")
    with pytest.raises(ValueError, match=r"q\[2\] = inf"):
        c.step(0.0, bad, qd, z, zd)
    state = c.state.copy()
    state[3] = float("nan")
    with pytest.raises(ValueError, match="state"):
        c.state = state
    with pytest.raises(ValueError, match="sigma0_hat"):
        c.sigma0_hat = [float("inf"), 1.0]
    w = c.w_hat
    w[0, 0] = float("nan")
    with pytest.raises(ValueError, match="finite"):
        c.w_hat = w


def test_a_finished_sim_raises_on_step():
    s = dualarm.Scenario().set("controller.rate", 1000).set("sim.duration", 0.005)
    sim = dualarm.Sim(s)
    sim.reset()
    tau = np.zeros(6)
    while not sim.done:
        sim.step(tau)
    steps = sim.steps
    with pytest.raises(dualarm.SimulationError, match="the simulation is done"):
        sim.step(tau)
    assert sim.steps == steps
    assert len(sim.result()) > 0


def test_empty_columns_are_refused():
    with pytest.raises(dualarm.ScenarioError, match="at least one row"):
        dualarm.Run.from_columns(dualarm.Scenario(), {})


def test_out_of_the_wrong_dtype_names_it():
    s = dualarm.Scenario().set("controller.rate", 1000)
    c = dualarm.Controller(s)
    with pytest.raises(ValueError, match="float64.*float32"):
        c.step(0.0, *start(s), out=np.zeros(6, dtype=np.float32))


def test_ctrl_c_stops_a_run_within_0_2_s():
    s = dualarm.Scenario().set("sim.duration", 600.0)
    sent = []

    def interrupt():
        sent.append(time.perf_counter())
        os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Timer(0.3, interrupt)
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        dualarm.run(s)
    stopped = time.perf_counter()
    timer.join()
    assert sent, "the run ended before the signal"
    assert stopped - sent[0] < 0.2, f"{stopped - sent[0]:.3f} s from Ctrl-C to the run's end"
