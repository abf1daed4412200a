"""Comparisons, sweeps and reports from Python: the same library calls as
the command line, so the same folders, byte for byte but wall times and run ids."""

import csv
import json
import shutil

import dualarm


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def summary_without_timing(path):
    s = json.loads(path.read_text())
    for k in ("wall_time_s", "run_id"):
        s.pop(k)
    return s


def test_compare_equals_the_cli(cli, tmp_path):
    py = dualarm.compare("controller.kind=paper,eq14", sets=["sim.duration=0.2"], out=tmp_path / "py", plots=False)
    out = cli("compare", "--vary", "controller.kind=paper,eq14", "--set", "sim.duration=0.2", "--out", tmp_path / "cli", "--no-plots")
    assert out.returncode == 0, out.stderr
    assert py["dir"] == tmp_path / "py" and py["report"] is None
    assert (tmp_path / "py" / "comparison.csv").read_bytes() == (tmp_path / "cli" / "comparison.csv").read_bytes()
    assert [r["folder"].name for r in py["runs"]] == ["kind=paper", "kind=eq14"]
    for r in py["runs"]:
        name = r["folder"].name
        for f in ("timeseries.csv", "scenario.toml"):
            assert (tmp_path / "py" / name / f).read_bytes() == (tmp_path / "cli" / name / f).read_bytes(), f"{name}/{f}"
        assert summary_without_timing(tmp_path / "py" / name / "summary.json") == summary_without_timing(tmp_path / "cli" / name / "summary.json")
        assert r["summary"]["status"] == r["status"] == "ok"
        assert r["settings"] == {"controller.kind": name.split("=")[1]}


def test_sweep_equals_the_cli_and_reports_progress(cli, tmp_path):
    seen = []
    args = dict(random="model.deviation=uniform(0,0.5)", samples=3, seed=3, sets=["sim.duration=0.2"], jobs=1, plots=False)
    py = dualarm.sweep(out=tmp_path / "py", progress=lambda done, total: seen.append((done, total)), **args)
    out = cli("sweep", "--random", "model.deviation=uniform(0,0.5)", "--samples", "3", "--seed", "3", "--set", "sim.duration=0.2",
              "--jobs", "1", "--out", tmp_path / "cli", "--no-plots")
    assert out.returncode == 0, out.stderr
    assert py["rows"] == 3 and py["failed"] == 0 and py["results"] == tmp_path / "py" / "results.csv"
    # one worker: the journal too is written in run order, so the whole folder is the CLI's
    for f in ("sweep.json", "journal.csv", "results.csv"):
        assert (tmp_path / "py" / f).read_bytes() == (tmp_path / "cli" / f).read_bytes(), f
    assert seen == [(1, 3), (2, 3), (3, 3)]
    # called again it continues: nothing left to run, the same results
    again = dualarm.sweep(out=tmp_path / "py", progress=False, **args)
    assert again["rows"] == 3
    assert (tmp_path / "py" / "results.csv").read_bytes() == (tmp_path / "cli" / "results.csv").read_bytes()


def test_report_equals_the_clis(cli, tmp_path):
    out = cli("run", "--set", "sim.duration=0.3", "--out", tmp_path / "a", "--no-plots")
    assert out.returncode == 0, out.stderr
    shutil.copytree(tmp_path / "a", tmp_path / "b")
    html = dualarm.report(tmp_path / "a")
    assert html == tmp_path / "a" / "report.html"
    out = cli("report", tmp_path / "b")
    assert out.returncode == 0, out.stderr
    names = sorted(p.name for p in (tmp_path / "a").iterdir())
    assert names == sorted(p.name for p in (tmp_path / "b").iterdir()) and "report.html" in names
    for n in names:
        assert (tmp_path / "a" / n).read_bytes() == (tmp_path / "b" / n).read_bytes(), n


def test_a_runs_steps_agree_everywhere(cli, tmp_path):
    sets = ["sim.duration=0.2"]
    r = dualarm.run(dualarm.Scenario().set("sim.duration", 0.2))
    c = dualarm.compare("controller.kind=paper", sets=sets, out=tmp_path / "cmp", plots=False)
    s = dualarm.sweep(grid="controller.kind=paper", sets=sets, out=tmp_path / "swp", plots=False, progress=False)
    folder = c["runs"][0]["folder"]
    steps = {
        "Run.summary": r.summary["steps"],
        "summary.json": json.loads((folder / "summary.json").read_text())["steps"],
        "comparison.csv": int(rows(tmp_path / "cmp" / "comparison.csv")[0]["steps"]),
        "results.csv": int(rows(s["results"])[0]["steps"]),
    }
    assert set(steps.values()) == {200}, steps
    assert r.summary["samples"] == len(r) == 201


def test_run_report_writes_the_folder_and_its_page(tmp_path):
    r = dualarm.run(dualarm.Scenario().set("sim.duration", 0.2))
    html = r.report(tmp_path / "run", window=(0.1, 0.2))
    assert html == tmp_path / "run" / "report.html" and html.is_file()
    assert (tmp_path / "run" / "timeseries.csv").is_file() and (tmp_path / "run" / "fig4_x.png").is_file()
