//! `dualarm run`, `compare`, `check`, `keys` and `--help`, as a user runs them.

mod cli_support;

use std::path::Path;

use cli_support::{dualarm, dualarm_in, s, scratch, summary};

const ISSUE2_COLUMNS: [&str; 25] = [
    "t", "x", "y", "theta", "x_d", "y_d", "theta_d", "f1", "lambda1", "mu1", "f2", "lambda2", "mu2", "tau1", "tau2", "tau3", "tau4", "tau5", "tau6", "q1",
    "q2", "q3", "q4", "q5", "q6",
];

/// The unit the table prints for an error axis.
fn header_unit(axis: &str) -> String {
    if axis == "theta" { "rad" } else { "m" }.to_string()
}

fn csv_lines(dir: &Path) -> Vec<String> {
    std::fs::read_to_string(dir.join("timeseries.csv")).unwrap().lines().map(String::from).collect()
}

#[test]
fn passive_run_writes_one_row_per_step_and_the_end_with_the_issue_2_header() {
    let dir = scratch("passive");
    let out = dualarm(&["run", "--set", "controller.kind=passive", "--set", "sim.duration=0.3", "--set", "sim.dt=1e-4", "--out", s(&dir)]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    let lines = csv_lines(&dir);
    let header: Vec<&str> = lines[0].split(',').collect();
    for c in ISSUE2_COLUMNS {
        assert!(header.contains(&c), "column {c} missing from {header:?}");
    }
    assert_eq!(header[..25], ISSUE2_COLUMNS, "the issue-2 columns come first, in order");
    assert_eq!(lines.len(), 1 + 3001, "3000 steps: t = 0, ..., 0.3 s");
    assert!(lines[3001].starts_with("0.3,"), "the last row is at t = duration: {}", &lines[3001][..20]);
    assert!(lines[1].starts_with("0,0.54,1.4,0,"), "first row at t = 0 at the start pose: {}", lines[1]);
    assert!(lines.iter().skip(1).all(|l| l.split(',').count() == header.len()));
    // a passive fall keeps the mirror symmetry: x = 0.54 and theta = 0 (issue 2)
    let last: Vec<f64> = lines[3001].split(',').map(|v| v.parse().unwrap()).collect();
    assert!((last[1] - 0.54).abs() < 1e-9 && last[3].abs() < 1e-9, "{:?}", &last[..4]);
    let sm = summary(&dir);
    assert_eq!(sm["status"], "ok");
    assert_eq!(sm["steps"], 3000);
    assert_eq!(sm["controller"]["kind"], "passive");
}

#[test]
fn default_run_prints_its_errors_beside_the_papers_and_writes_every_file() {
    let dir = scratch("default_run");
    let out = dualarm_in(Some(&dir), &["run"]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    // the printed rows hold this run's figures beside the paper's
    let sm_printed = |label: &str| -> Vec<String> {
        let line = out.stdout.lines().find(|l| l.starts_with(label)).unwrap_or_else(|| panic!("{label} missing from\n{}", out.stdout));
        line[label.len()..].split_whitespace().map(String::from).collect()
    };
    let runs: Vec<_> = std::fs::read_dir(dir.join("runs")).unwrap().map(|e| e.unwrap().path()).collect();
    assert_eq!(runs.len(), 1);
    let run = &runs[0];
    let name = run.file_name().unwrap().to_str().unwrap();
    assert!(name.starts_with("paper-") && name.len() == "paper-yyyymmdd-hhmmss".len(), "{name}");
    let files: Vec<String> = std::fs::read_dir(run).unwrap().map(|e| e.unwrap().file_name().into_string().unwrap()).collect();
    for f in ["timeseries.csv", "summary.json", "scenario.toml"] {
        assert!(files.contains(&f.to_string()), "{f} missing: {files:?}");
    }
    assert!(files.iter().all(|f| !f.ends_with(".tmp")), "{files:?}");
    let sm = summary(run);
    // the figures are those of the recorded rows: the largest and the last |e|
    let lines = csv_lines(run);
    let header: Vec<&str> = lines[0].split(',').collect();
    for (axis, col, label, paper) in
        [("x", "e_x", "max |e_x|", "5.000e-3"), ("y", "e_y", "max |e_y|", "6.000e-4"), ("theta", "e_theta", "max |e_theta|", "1.500e-2")]
    {
        let k = header.iter().position(|h| *h == col).unwrap();
        let e: Vec<f64> = lines[1..].iter().map(|l| l.split(',').nth(k).unwrap().parse::<f64>().unwrap().abs()).collect();
        let max = e.iter().cloned().fold(0.0, f64::max);
        assert_eq!(sm["max_abs_error"][axis].as_f64().unwrap(), max, "max_abs_error.{axis}");
        assert_eq!(sm["final_abs_error"][axis].as_f64().unwrap(), e[e.len() - 1], "final_abs_error.{axis}");
        let printed = sm_printed(label);
        assert_eq!(printed, [header_unit(axis), format!("{max:.3e}"), paper.to_string()], "{label}");
    }
    assert!(sm["min_normal_force"]["f1"].is_f64() && sm["min_normal_force"]["f2"].is_f64());
    assert!(sm["max_abs_torque"].as_f64().unwrap() > 0.0);
    assert_eq!(sm["steps"], 3000);
    assert!(sm["wall_time_s"].as_f64().unwrap() > 0.0);
    assert_eq!((sm["status"].as_str(), sm["error"].is_null()), (Some("ok"), true));
    assert_eq!(
        (sm["scenario"].as_str(), sm["controller"]["kind"].as_str(), sm["controller"]["variant"].as_str(), sm["plant"].as_str()),
        (Some("paper"), Some("paper"), Some("paper"), Some("rigid"))
    );
    assert_eq!(sm["paper"]["max_abs_error"]["x"], 0.005);
    for key in ["max_friction_ratio", "max_slip", "max_gap"] {
        assert!(sm[key].get("1").is_some() && sm[key].get("2").is_some(), "{key}");
    }
    assert!(sm.get("dropped_at").is_some());
    // a second run in the same second gets its own folder
    let again = dualarm_in(Some(&dir), &["run", "--set", "sim.duration=0.01"]);
    assert_eq!(again.code, 0);
    assert_eq!(std::fs::read_dir(dir.join("runs")).unwrap().count(), 2);
}

#[test]
fn rerunning_scenario_toml_reproduces_the_timeseries_byte_for_byte() {
    let dir = scratch("rerun");
    let (a, b) = (dir.join("a"), dir.join("b"));
    let partial = dir.join("mine.toml");
    std::fs::write(&partial, "[sim]\nduration = 0.5\ninitial_offset = [0.01, -0.005, 0.02]\n\n[controller]\nkind = \"paper\"\nvariant = \"split\"\n").unwrap();
    let first = dualarm(&["run", s(&partial), "--set", "model.deviation=0.5", "--set", "controller.rbf.w0=3", "--out", s(&a)]);
    assert_eq!(first.code, 0, "{}", first.stderr);
    let second = dualarm(&["run", s(&a.join("scenario.toml")), "--out", s(&b)]);
    assert_eq!(second.code, 0, "{}", second.stderr);
    let (ta, tb) = (std::fs::read(a.join("timeseries.csv")).unwrap(), std::fs::read(b.join("timeseries.csv")).unwrap());
    assert_eq!(ta.len(), tb.len());
    assert!(ta == tb, "timeseries.csv differs between the run and the rerun of its scenario.toml");
    assert_eq!(std::fs::read(a.join("scenario.toml")).unwrap(), std::fs::read(b.join("scenario.toml")).unwrap());
    let resolved = std::fs::read_to_string(a.join("scenario.toml")).unwrap();
    assert!(resolved.contains("name = \"mine\"") && resolved.contains("variant = \"split\"") && resolved.contains("deviation = 0.5"), "{resolved}");
    assert_eq!(csv_lines(&a).len(), 502);
}

#[test]
fn compare_over_two_controllers_matches_the_single_runs() {
    let dir = scratch("compare");
    let cmp = dir.join("cmp");
    let out =
        dualarm(&["compare", "--vary", "controller.kind=paper,eq14", "--set", "sim.duration=0.6", "--set", "sim.initial_offset=[0.005,0,0]", "--out", s(&cmp)]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    let mut rdr = csv::Reader::from_path(cmp.join("comparison.csv")).unwrap();
    let header: Vec<String> = rdr.headers().unwrap().iter().map(String::from).collect();
    let rows: Vec<csv::StringRecord> = rdr.records().map(|r| r.unwrap()).collect();
    assert_eq!(rows.len(), 2);
    let col = |name: &str| header.iter().position(|h| h == name).unwrap_or_else(|| panic!("{name} not in {header:?}"));
    for (row, kind) in rows.iter().zip(["paper", "eq14"]) {
        assert_eq!(&row[col("controller.kind")], kind);
        assert_eq!(&row[col("status")], "ok");
        let folder = cmp.join(&row[col("run")]);
        assert_eq!(folder.file_name().unwrap().to_str().unwrap(), format!("kind={kind}"));
        let single = dir.join(format!("single-{kind}"));
        let one = dualarm(&[
            "run",
            "--set",
            "sim.duration=0.6",
            "--set",
            "sim.initial_offset=[0.005,0,0]",
            "--set",
            &format!("controller.kind={kind}"),
            "--out",
            s(&single),
        ]);
        assert_eq!(one.code, 0, "{}", one.stderr);
        assert!(std::fs::read(folder.join("timeseries.csv")).unwrap() == std::fs::read(single.join("timeseries.csv")).unwrap(), "{kind}: timeseries differ");
        let sm = summary(&single);
        let fig = |name: &str| row[col(name)].parse::<f64>().unwrap();
        for (c, axis) in [("x", "x"), ("y", "y"), ("theta", "theta")] {
            assert_eq!(fig(&format!("max_abs_error_{c}")), sm["max_abs_error"][axis].as_f64().unwrap(), "{kind} max {axis}");
            assert_eq!(fig(&format!("final_abs_error_{c}")), sm["final_abs_error"][axis].as_f64().unwrap(), "{kind} final {axis}");
        }
        assert_eq!(fig("min_normal_force_f1"), sm["min_normal_force"]["f1"].as_f64().unwrap());
        assert_eq!(fig("min_normal_force_f2"), sm["min_normal_force"]["f2"].as_f64().unwrap());
        assert_eq!(fig("max_abs_torque"), sm["max_abs_torque"].as_f64().unwrap());
        // the printed table shows the same figures
        let printed = format!("{:.3e}", sm["max_abs_error"]["x"].as_f64().unwrap());
        assert!(out.stdout.lines().any(|l| l.contains(kind) && l.contains(&printed)), "{printed} for {kind} not in\n{}", out.stdout);
    }
    // the two controllers differ, so the comparison is not of one run twice
    assert_ne!(rows[0][col("max_abs_error_x")], rows[1][col("max_abs_error_x")]);
}

#[test]
fn compare_builds_a_grid_of_every_combination() {
    let dir = scratch("grid");
    let out = dualarm(&[
        "compare",
        "--vary",
        "controller.kind=eq14,computed-torque",
        "--vary",
        "model.deviation=0,0.3",
        "--set",
        "sim.duration=0.1",
        "--out",
        s(&dir),
    ]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    let mut subs: Vec<String> =
        std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap()).filter(|e| e.path().is_dir()).map(|e| e.file_name().into_string().unwrap()).collect();
    subs.sort();
    assert_eq!(subs, ["kind=computed-torque_deviation=0", "kind=computed-torque_deviation=0.3", "kind=eq14_deviation=0", "kind=eq14_deviation=0.3"]);
}

#[test]
fn a_run_that_fails_numerically_keeps_its_rows_and_exits_1() {
    // a passive fall from the start pose carries the arms out of reach
    let dir = scratch("failing");
    let out = dualarm(&["run", "--set", "controller.kind=passive", "--set", "sim.duration=5", "--out", s(&dir)]);
    assert_eq!(out.code, 1, "stdout {}\nstderr {}", out.stdout, out.stderr);
    assert!(!out.stderr.contains("panicked"));
    assert!(out.stderr.contains("run failed at t = "), "{}", out.stderr);
    let sm = summary(&dir);
    assert_eq!(sm["status"], "failed");
    let steps = sm["steps"].as_u64().unwrap() as usize;
    assert!(steps > 0 && steps < 5000, "{steps}");
    assert!(sm["error"].as_str().unwrap().contains("t = "));
    assert_eq!(csv_lines(&dir).len(), steps + 1);
}

#[test]
fn check_reports_reach_sigma_min_and_the_initial_angles() {
    let out = dualarm(&["check"]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    for text in ["smallest sigma_min(J_1)", "smallest sigma_min(J_2)", "at t = ", "q1 = 2.969718", "q2 = -2.403774", "q4 = 0.171874"] {
        assert!(out.stdout.contains(text), "{text} missing from\n{}", out.stdout);
    }
    let bad = dualarm(&["check", "--set", "trajectory.end=[1.2,3.5,0]"]);
    assert_eq!(bad.code, 2);
}

#[test]
fn keys_lists_every_key_with_its_default_and_unit() {
    let out = dualarm(&["keys"]);
    assert_eq!(out.code, 0);
    for text in ["sim.dt", "0.001", "controller.rbf.w0", "arms.left.links[k].mass", "1.5 / 1.2 / 1.0", "object.inertia", "kg m^2"] {
        assert!(out.stdout.contains(text), "{text} missing from\n{}", out.stdout);
    }
}

#[test]
fn help_documents_every_option() {
    for (cmd, options) in [
        ("run", &["SCENARIO", "--set", "--out", "KEY=VALUE"][..]),
        ("compare", &["SCENARIO", "--vary", "--set", "--out"]),
        ("check", &["SCENARIO", "--set"]),
        ("keys", &[]),
    ] {
        let out = dualarm(&[cmd, "--help"]);
        assert_eq!(out.code, 0);
        for o in options {
            assert!(out.stdout.contains(o), "{cmd} --help lacks {o}:\n{}", out.stdout);
        }
    }
    let top = dualarm(&["--help"]);
    for cmd in ["run", "compare", "check", "keys"] {
        assert!(top.stdout.contains(cmd));
    }
}

#[test]
fn a_dropped_object_is_an_outcome_not_a_failure() {
    // the paper's F^d has no squeeze: on finger pads the object falls within 7 ms
    let dir = scratch("dropped");
    let out = dualarm(&["run", "--set", "plant.kind=friction", "--set", "sim.dt=1e-4", "--set", "sim.duration=0.05", "--no-plots", "--out", s(&dir)]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert!(out.stdout.contains("DROPPED at t = "), "{}", out.stdout);
    assert!(!out.stderr.contains("panicked"), "{}", out.stderr);
    let sm = summary(&dir);
    assert_eq!(sm["status"], "dropped");
    let t = sm["dropped_at"].as_f64().expect("dropped_at is a time");
    assert!(t > 0.0 && t < 0.05, "{t}");
    let lines = csv_lines(&dir);
    let held = lines[0].split(',').position(|c| c == "held").unwrap();
    let last: Vec<&str> = lines[lines.len() - 1].split(',').collect();
    assert_eq!(last[held], "0", "the last row records the drop");
    // with the squeeze the same run holds the object
    let dir = scratch("held");
    let out = dualarm(&[
        "run",
        "--set",
        "plant.kind=friction",
        "--set",
        "sim.dt=1e-4",
        "--set",
        "sim.duration=0.05",
        "--set",
        "controller.squeeze=auto",
        "--no-plots",
        "--out",
        s(&dir),
    ]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    let sm = summary(&dir);
    assert_eq!(sm["status"], "ok");
    assert!(sm["dropped_at"].is_null());
    assert_eq!(sm["steps"], 500);
}

#[test]
fn two_default_runs_started_at_once_land_in_two_folders() {
    let dir = scratch("concurrent_default");
    let spawn = || {
        std::process::Command::new(env!("CARGO_BIN_EXE_dualarm"))
            .args(["run", "--set", "sim.duration=0.05", "--no-plots"])
            .current_dir(&dir)
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap()
    };
    let (a, b) = (spawn(), spawn());
    for child in [a, b] {
        let o = child.wait_with_output().unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    let runs: Vec<_> = std::fs::read_dir(dir.join("runs")).unwrap().map(|e| e.unwrap().path()).collect();
    assert_eq!(runs.len(), 2, "{runs:?}");
    for r in &runs {
        assert_eq!(summary(r)["status"], "ok", "{}", r.display());
        assert!(r.join("timeseries.csv").is_file());
    }
}
