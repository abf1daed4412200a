"""The package's Scenario and run() against the command line: the same
numbers for the reference and for a partial scenario with sets (equal to the
last printed digit of timeseries.csv), the same files, the same messages."""

import json
import pickle
import threading
import time
from decimal import Decimal, localcontext

import numpy as np
import pytest

import dualarm
from conftest import read_csv, same

PARTIAL = 'name = "partial"\n[object]\nmass = 2.0\n\n[sim]\ninitial_offset = [0.01, 0.0, 0.0]\n'
SETS = [("controller.kind", "eq14"), ("sim.duration", 0.5), ("controller.gains.ks", [20, 20, 20, 15, 15, 15])]


def printed_time(t, step):
    """The `t` column's value for the simulation's time t = k * step: the
    double nearest the exact decimal k x step (docs/outputs.md)."""
    k = round(t / step)
    assert k * step == t, (t, step)
    with localcontext() as c:
        c.prec = 60
        return float(Decimal(k) * Decimal(repr(step)))


def assert_run_equals_csv(run, csv_path):
    names, cols = read_csv(csv_path)
    assert names == dualarm.columns() == list(run.timeseries)
    ts = run.timeseries
    step = run.summary["dt"]
    for n in names:
        got = ts[n]
        assert got.dtype == np.float64 and got.shape == (len(cols[n]),), n
        want = [printed_time(t, step) for t in got.tolist()] if n == "t" else got.tolist()
        bad = [k for k, (a, b) in enumerate(zip(want, cols[n])) if not same(a, b)]
        assert not bad, f"column {n} differs at rows {bad[:5]}: {want[bad[0]]!r} vs {cols[n][bad[0]]!r}"
    # the printed time is the decimal, not the simulation's double (0.009, not 0.009000000000000001)
    assert any(a != b for a, b in zip(ts["t"].tolist(), cols["t"]))


def assert_summary_equals_json(run, path):
    expected = json.loads(path.read_text())
    got = run.summary
    # exactly summary.json's keys, in its order (one writer for both)
    assert list(got) == list(expected)
    for key, value in got.items():
        if key in ("wall_time_s", "run_id", "files"):
            continue  # timing, and what only a written folder has
        assert value == expected[key], key
    assert got["run_id"] is None and got["files"] is None


def test_reference_run_equals_the_cli(cli, tmp_path):
    r = dualarm.run(dualarm.Scenario())
    out = cli("run", "--out", tmp_path / "cli", "--no-plots")
    assert out.returncode == 0, out.stderr
    assert r.status == "ok" and len(r) == 3001 and r.summary["steps"] == 3000
    assert_run_equals_csv(r, tmp_path / "cli" / "timeseries.csv")
    assert_summary_equals_json(r, tmp_path / "cli" / "summary.json")
    # the run folder the package writes has the CLI's bytes
    r.write(tmp_path / "py")
    for f in ["timeseries.csv", "scenario.toml"]:
        assert (tmp_path / "py" / f).read_bytes() == (tmp_path / "cli" / f).read_bytes(), f


@pytest.mark.parametrize("sets", [[], [("plant.kind", "friction"), ("controller.squeeze", "auto"), ("sim.duration", 0.2)]])
def test_table_is_the_one_the_cli_prints(cli, tmp_path, sets):
    s = dualarm.Scenario()
    for k, v in sets:
        s = s.set(k, v)
    table = dualarm.run(s).table()
    args = sum((["--set", f"{k}={v}"] for k, v in sets), [])
    out = cli("run", "--out", tmp_path / "cli", "--no-plots", *args)
    assert out.returncode == 0, out.stderr
    # one table for both front ends, the pads' rows included
    assert table in out.stdout
    assert ("held" in table) == bool(sets)


def test_partial_scenario_with_sets_equals_the_cli(cli, tmp_path):
    path = tmp_path / "partial.toml"
    path.write_text(PARTIAL)
    s = dualarm.Scenario.from_file(path)
    for key, value in SETS:
        s.set(key, value)
    r = dualarm.run(s)
    args = ["run", path, "--out", tmp_path / "cli", "--no-plots"]
    args += [a for k, v in SETS for a in ("--set", f"{k}={json.dumps(v).replace(' ', '') if not isinstance(v, str) else v}")]
    out = cli(*args)
    assert out.returncode == 0, out.stderr
    assert r.summary["controller"]["kind"] == "eq14" and len(r) == 501
    assert_run_equals_csv(r, tmp_path / "cli" / "timeseries.csv")
    assert_summary_equals_json(r, tmp_path / "cli" / "summary.json")
    # scenario.toml holds the scenario as run: the step the plant chose (sim.dt) resolved
    assert r.scenario.to_toml() == (tmp_path / "cli" / "scenario.toml").read_text()
    assert "dt = " not in s.to_toml().split("[sim]")[1].split("[")[0]
    # from a string: the same scenario
    t = dualarm.Scenario.from_toml(PARTIAL)
    for key, value in SETS:
        t.set(key, value)
    assert t == s


@pytest.mark.parametrize(
    "key,value,cli_set",
    [
        ("object.mas", 1, "object.mas=1"),
        ("controller.kind", "pid", "controller.kind=pid"),
        ("sim.initial_offset", [0.01, 0], "sim.initial_offset=[0.01,0]"),
        ("sim.dt", "fast", "sim.dt=fast"),
    ],
)
def test_set_errors_carry_the_cli_message(cli, key, value, cli_set):
    s = dualarm.Scenario()
    before = s.to_toml()
    with pytest.raises(dualarm.ScenarioError) as e:
        s.set(key, value)
    assert isinstance(e.value, ValueError)
    out = cli("check", "--set", cli_set)
    assert out.returncode == 2
    message = out.stderr.strip().removeprefix("error: ")
    # the CLI writes the value as the user typed it; the package as its TOML literal
    assert str(e.value).replace(" ", "") == message.replace(" ", ""), (str(e.value), message)
    assert key.split(".")[0] in str(e.value)
    assert s.to_toml() == before, "a refused set leaves the scenario unchanged"


def test_invalid_scenario_is_refused_by_run_with_the_cli_message(cli):
    s = dualarm.Scenario().set("object.mass", -1)
    with pytest.raises(dualarm.ScenarioError) as e:
        dualarm.run(s)
    out = cli("run", "--set", "object.mass=-1", "--no-plots")
    assert out.returncode == 2
    assert str(e.value) == out.stderr.strip().removeprefix("error: ")
    assert "object.mass" in str(e.value)


def test_scenario_pickles_and_round_trips_through_toml():
    s = dualarm.Scenario().set("controller.rbf.w0", 0).set("arms.left.links[1].mass", 2)
    assert pickle.loads(pickle.dumps(s)) == s
    assert dualarm.Scenario.from_toml(s.to_toml()) == s
    assert s != dualarm.Scenario()


def test_runs_in_threads_release_the_gil():
    s = dualarm.Scenario().set("sim.duration", 1.0)
    span = {}
    ticks = []
    done = threading.Event()

    def work():
        span["start"] = time.perf_counter()
        span["summary"] = dualarm.run(s).summary["max_abs_error"]
        span["end"] = time.perf_counter()
        done.set()

    def python_loop():
        # pure Python: it runs only while no other thread holds the GIL
        while not done.is_set():
            ticks.append(time.perf_counter())

    a, b = threading.Thread(target=work), threading.Thread(target=python_loop)
    a.start()
    b.start()
    a.join()
    b.join()
    inside = [t for t in ticks if span["start"] < t < span["end"]]
    # while the run simulates, the other thread keeps running Python: the two overlap
    assert len(inside) > 100, f"{len(inside)} Python steps of the other thread during a {span['end'] - span['start']:.3f} s run"
    assert span["summary"] == dualarm.run(s).summary["max_abs_error"]


def test_to_pandas_or_import_error():
    r = dualarm.run(dualarm.Scenario().set("sim.duration", 0.01))
    try:
        import pandas  # noqa: F401
    except ImportError:
        with pytest.raises(ImportError):
            r.to_pandas()
        return
    df = r.to_pandas()
    assert list(df.columns) == dualarm.columns() and len(df) == len(r)
