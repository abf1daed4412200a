"""Controller and Sim against the library's own sampled-data loop
(``controller.rate``): the same τ on the same recorded states, the same run
when a Python loop closes Sim with Controller, pickling that continues
identically, and no allocation per step with ``out=``."""

import itertools
import pickle
import tracemalloc

import numpy as np
import pytest

import dualarm

TAU = [f"tau{k}" for k in range(1, 7)]
Q = [f"q{k}" for k in range(1, 7)]
QDOT = [f"qdot{k}" for k in range(1, 7)]


def sampled(duration=3.0, **sets):
    s = dualarm.Scenario().set("controller.rate", 1000).set("sim.duration", duration)
    for k, v in sets.items():
        s.set(k.replace("__", "."), v)
    return s


def rows(run):
    ts = run.timeseries
    q = np.stack([ts[c] for c in Q], axis=1)
    qd = np.stack([ts[c] for c in QDOT], axis=1)
    z = np.stack([ts["x"], ts["y"], ts["theta"]], axis=1)
    zd = np.stack([ts["xdot"], ts["ydot"], ts["thetadot"]], axis=1)
    tau = np.stack([ts[c] for c in TAU], axis=1)
    return ts["t"], q, qd, z, zd, tau


@pytest.mark.parametrize("kind", ["paper", "paper-no-nn", "eq14", "computed-torque"])
def test_controller_step_equals_the_library_on_recorded_states(kind):
    # `sensors.velocity = "exact"`: exact sensors, so the library's controller sees its
    # kinematics made from (q, z, ż) as Controller.step makes them
    s = sampled(controller__kind=kind, sensors__velocity="exact")
    run = dualarm.run(s)
    assert run.status == "ok"
    t, q, qd, z, zd, tau = rows(run)
    ts = run.timeseries
    c = dualarm.Controller(s)
    assert c.period == 1e-3
    for k in range(len(t)):
        if kind in ("paper", "paper-no-nn"):
            # the state the library's controller held at t_k
            assert np.array_equal(c.sigma0_hat, [ts["m_hat"][k], ts["j_hat"][k]]), k
            assert c.w_hat_norm == ts["w_hat_norm"][k], k
        got = c.step(t[k], q[k], qd[k], z[k], zd[k])
        assert np.array_equal(got, tau[k]), f"row {k}: {got} vs {tau[k]}"


def test_controller_step_matches_ideal_measurement_to_rounding():
    # without `sensors` the library measures the rigid grasp through its
    # inverse kinematics (cos q from the closed form, not from q): equal to rounding
    s = sampled(duration=1.0)
    t, q, qd, z, zd, tau = rows(dualarm.run(s))
    c = dualarm.Controller(s)
    got = np.array([c.step(t[k], q[k], qd[k], z[k], zd[k]) for k in range(len(t))])
    np.testing.assert_allclose(got, tau, rtol=1e-9, atol=1e-9 * np.abs(tau).max())


def test_pickled_controller_continues_identically():
    s = sampled(duration=0.4, sensors__velocity="exact")
    t, q, qd, z, zd, tau = rows(dualarm.run(s))
    a = dualarm.Controller(s)
    for k in range(200):
        a.step(t[k], q[k], qd[k], z[k], zd[k])
    b = pickle.loads(pickle.dumps(a))
    assert np.array_equal(a.state, b.state) and a.state.size == 50 * 6 + 2
    for k in range(200, len(t)):
        ta = a.step(t[k], q[k], qd[k], z[k], zd[k])
        tb = b.step(t[k], q[k], qd[k], z[k], zd[k])
        assert np.array_equal(ta, tb) and np.array_equal(ta, tau[k]), k


def test_controller_state_is_settable_and_checked():
    s = sampled(duration=0.1)
    c = dualarm.Controller(s)
    assert c.w_hat.shape == (50, 6) and np.all(c.w_hat == 6.0)
    args = (0.0, np.zeros(6), np.zeros(6), np.array([0.54, 1.4, 0.0]), np.zeros(3))
    q0 = dualarm.Model(s).joint_angles(args[3])
    tau_w6 = c.step(0.0, q0, *args[2:])
    c.reset()
    c.w_hat = np.zeros((50, 6))
    tau_w0 = c.step(0.0, q0, *args[2:])
    assert not np.array_equal(tau_w6, tau_w0)
    c.sigma0_hat = [2.0, 0.1]
    assert np.array_equal(c.sigma0_hat, [2.0, 0.1])
    with pytest.raises(ValueError, match="302 values"):
        c.state = [0.0] * 3
    with pytest.raises(ValueError, match="q: expected 6 values"):
        c.step(0.0, [0.0] * 5, *args[2:])
    with pytest.raises(ValueError, match=r"z\[1\]"):
        c.step(0.0, q0, np.zeros(6), [0.54, float("nan"), 0.0], np.zeros(3))


def test_controller_with_out_allocates_no_array_per_step():
    s = sampled(duration=0.1)
    c = dualarm.Controller(s)
    z = np.array([0.54, 1.4, 0.0])
    q, qd, zd, t = dualarm.Model(s).joint_angles(z), np.zeros(6), np.zeros(3), 0.0
    out = np.empty(6)
    assert c.step(t, q, qd, z, zd, out=out) is out
    step = c.step

    def with_out(n):
        for _ in itertools.repeat(None, n):
            step(t, q, qd, z, zd, out=out)

    def without_out(n):
        for _ in itertools.repeat(None, n):
            step(t, q, qd, z, zd)

    def traced(f, n=5000):
        f(10)
        tracemalloc.start()
        tracemalloc.reset_peak()
        base = tracemalloc.get_traced_memory()[0]
        f(n)
        current, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
        return current - base, peak - base

    kept_out, peak_out = traced(with_out)
    kept, peak = traced(without_out)
    assert kept_out == 0 and kept == 0, "nothing accumulates over 5000 steps"
    # without out= each step allocates (and frees) its array of 6 doubles; with
    # out= the transient is smaller than that array's 48 bytes of data alone
    assert peak_out + 48 <= peak, (peak_out, peak)


def test_sim_closed_by_controller_reproduces_the_library_run():
    s = sampled(duration=1.0, sensors__velocity="exact")
    lib = dualarm.run(s)
    sim = dualarm.Sim(s)
    c = dualarm.Controller(s)
    obs = sim.reset()
    tau = np.empty(6)
    while not sim.done:
        c.step(obs["t"], obs["q"], obs["qdot"], obs["z"], obs["zdot"], out=tau)
        obs = sim.step(tau)
        assert obs["held"]
    mine = sim.result()
    # N periods, N + 1 rows: the start of each period and the end, t = N T
    assert sim.steps == 1000 and len(mine) == len(lib) == sim.steps + 1
    a, b = mine.timeseries, lib.timeseries
    assert a["t"][-1] == b["t"][-1] == sim.t_now
    for col in ["t", "x", "y", "theta", "xdot", "ydot", "thetadot", "x_d", "y_d", "e_x"] + Q:
        assert np.array_equal(a[col], b[col]), col
    # the end row's τ (and the contact wrenches under it): the library records the
    # torque its controller would apply next, Sim the one held over the last period
    for col in ["f1", "lambda1", "mu1", "f2"] + TAU:
        assert np.array_equal(a[col][:-1], b[col][:-1]), col
    assert np.array_equal([a[c][-1] for c in TAU], tau)
    assert mine.summary["controller"]["kind"] == "python"
    assert mine.summary["max_abs_error"] == lib.summary["max_abs_error"]


def test_sim_run_folder_is_read_by_dualarm_report(cli, tmp_path):
    s = sampled(duration=0.05)
    sim = dualarm.Sim(s, controller="zero-torque")
    sim.reset()
    for _ in range(sim.steps):
        sim.step(np.zeros(6))
    out = sim.result().write(tmp_path / "mine")
    assert sorted(p.name for p in out.iterdir()) >= ["scenario.toml", "summary.json", "timeseries.csv"]
    rep = cli("report", out)
    assert rep.returncode == 0, rep.stderr
    assert (out / "report.html").exists()


def test_sim_on_pads_drops_the_object_without_torque():
    s = dualarm.Scenario().set("plant.kind", "friction").set("controller.rate", 1000).set("sim.duration", 0.05)
    sim = dualarm.Sim(s)
    obs = sim.reset()
    assert obs["held"] and obs["wrench"].shape == (2, 3)
    held = []
    while not sim.done:
        obs = sim.step(np.zeros(6))
        held.append(obs["held"])
    assert not held[-1], "unpowered arms cannot hold the object on pads"
    assert sim.result().summary["status"] == "dropped"
