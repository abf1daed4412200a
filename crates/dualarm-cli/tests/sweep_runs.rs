//! `dualarm sweep` and `dualarm merge` end to end, on short runs: results
//! identical whatever --jobs; a killed sweep resumed to the same results.csv;
//! shards merged into the single sweep's results.csv; bad arguments exit 2.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_dualarm"))
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("dualarm-sweep-test-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// A sweep of `runs` = 2 × samples short runs (0.2 s simulated) into `out`.
fn sweep_args(out: &Path, samples: usize, extra: &[&str]) -> Vec<String> {
    let mut a: Vec<String> =
        ["sweep", "--grid", "controller.kind=paper,eq14", "--random", "model.deviation=uniform(0,0.5)", "--random", "object.mass=uniform(0.5,2)"]
            .map(String::from)
            .to_vec();
    a.extend(["--samples".into(), samples.to_string(), "--seed".into(), "42".into(), "--set".into(), "sim.duration=0.2".into(), "--no-plots".into()]);
    a.extend(["--out".into(), out.display().to_string()]);
    a.extend(extra.iter().map(|s| s.to_string()));
    a
}

fn run_ok(args: &[String]) -> Output {
    let o = bin().args(args).output().unwrap();
    assert!(o.status.success(), "{args:?}: {}", String::from_utf8_lossy(&o.stderr));
    o
}

fn results(dir: &Path) -> String {
    std::fs::read_to_string(dir.join("results.csv")).unwrap()
}

#[test]
fn results_do_not_depend_on_jobs() {
    let (a, b) = (tmp("jobs1"), tmp("jobs2"));
    run_ok(&sweep_args(&a, 3, &["--jobs", "1"]));
    run_ok(&sweep_args(&b, 3, &["--jobs", "2"]));
    let ra = results(&a);
    assert_eq!(ra.lines().count(), 1 + 6);
    assert!(ra.starts_with("run,controller.kind,model.deviation,object.mass,status,max_abs_error_x,"), "{ra}");
    assert_eq!(ra, results(&b));
    // the random values differ between runs and lie in their ranges
    let dev: Vec<f64> = ra.lines().skip(1).map(|l| l.split(',').nth(2).unwrap().parse().unwrap()).collect();
    assert!(dev.iter().all(|d| (0.0..0.5).contains(d)) && dev[0] != dev[1], "{dev:?}");
}

#[test]
fn a_killed_sweep_resumes_to_the_same_results() {
    let (whole, killed) = (tmp("whole"), tmp("killed"));
    run_ok(&sweep_args(&whole, 100, &["--jobs", "1"]));
    let mut child =
        bin().args(sweep_args(&killed, 100, &["--jobs", "1"])).stdout(std::process::Stdio::null()).stderr(std::process::Stdio::null()).spawn().unwrap();
    let journal = killed.join("journal.csv");
    let start = Instant::now();
    // kill once a few runs are journalled
    let mut n = 0;
    while start.elapsed() < Duration::from_secs(60) && n < 3 {
        n = std::fs::read_to_string(&journal).map(|t| t.lines().count()).unwrap_or(0);
        std::thread::sleep(Duration::from_millis(1));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let at_kill = std::fs::read_to_string(&journal).unwrap().lines().count();
    assert!(at_kill < 200 && !killed.join("results.csv").exists(), "the kill came after the sweep ended ({at_kill} runs)");
    // a kill in the middle of a write leaves a partial line: the restart drops it
    use std::io::Write;
    std::fs::OpenOptions::new().append(true).open(&journal).unwrap().write_all(b"199,eq14,0.1").unwrap();
    run_ok(&sweep_args(&killed, 100, &["--jobs", "2"]));
    assert_eq!(results(&killed), results(&whole));
    // a finished sweep started again runs nothing and rewrites the same file
    let o = run_ok(&sweep_args(&killed, 100, &["--jobs", "2"]));
    assert!(String::from_utf8_lossy(&o.stderr).contains("(200 already done)"));
    assert_eq!(results(&killed), results(&whole));
}

#[test]
fn shards_merge_into_the_single_sweep() {
    let whole = tmp("single");
    run_ok(&sweep_args(&whole, 4, &[]));
    let shards: Vec<PathBuf> = (1..=3).map(|k| tmp(&format!("shard{k}"))).collect();
    for (k, d) in shards.iter().enumerate() {
        run_ok(&sweep_args(d, 4, &["--shard", &format!("{}/3", k + 1)]));
    }
    let merged = tmp("merged");
    let mut args = vec!["merge".to_string()];
    args.extend(shards.iter().map(|d| d.display().to_string()));
    args.extend(["--out".into(), merged.display().to_string(), "--no-plots".into()]);
    run_ok(&args);
    assert_eq!(results(&merged), results(&whole));
    // a missing shard is refused
    let o =
        bin().args(["merge", &shards[0].display().to_string(), &shards[1].display().to_string(), "--out", &tmp("m2").display().to_string()]).output().unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("missing shards 3/3"), "{}", String::from_utf8_lossy(&o.stderr));
}

#[test]
fn bad_arguments_exit_2_with_a_clear_message() {
    let out = tmp("bad");
    let cases: [(usize, &[&str], &str); 6] = [
        (0, &[], "--samples 0"),
        (2, &["--random", "model.deviation=uniform(1,0)"], "less than"),
        (2, &["--random", "model.deviation=normal(0,1)"], "uniform(A,B)"),
        (2, &["--shard", "4/3"], "--shard 4/3"),
        (2, &["--grid", "model.devation=0,1"], "unknown key"),
        (2, &["--jobs", "0"], "--jobs 0"),
    ];
    for (samples, extra, want) in cases {
        let o = bin().args(sweep_args(&out, samples, extra)).output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{extra:?}: {err}");
        assert!(err.contains(want), "{extra:?}: {err}");
    }
    // a folder holding another sweep is not overwritten
    let d = tmp("other");
    run_ok(&sweep_args(&d, 1, &[]));
    let mut args = sweep_args(&d, 1, &[]);
    let seed = args.iter().position(|a| a == "--seed").unwrap();
    args[seed + 1] = "43".into();
    let o = bin().args(&args).output().unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("different sweep (its --seed differ"), "{}", String::from_utf8_lossy(&o.stderr));
}

#[test]
fn a_sweep_row_refuses_what_a_run_refuses() {
    // an end pose out of reach: `run` refuses it before simulating
    let end = "trajectory.end=[3.5,1.6,0]";
    // (the path reaches it within the run: trajectory.duration = sim.duration)
    let run = bin()
        .args(["run", "--set", end, "--set", "trajectory.duration=0.2", "--set", "sim.duration=0.2", "--no-plots", "--out"])
        .arg(tmp("unreachable-run"))
        .output()
        .unwrap();
    assert_eq!(run.status.code(), Some(2));
    let message = String::from_utf8_lossy(&run.stderr);
    assert!(message.contains("the planned path (trajectory.*) cannot be followed"), "{message}");
    // the same value as a grid row: a failed row naming the same reason, nothing simulated
    let dir = tmp("unreachable-sweep");
    let grid = format!("{end},[1.2,1.9,0.349]");
    let args: Vec<String> = ["sweep", "--grid", &grid, "--set", "trajectory.duration=0.2", "--set", "sim.duration=0.2", "--no-plots", "--jobs", "1", "--out"]
        .iter()
        .map(|s| s.to_string())
        .chain([dir.display().to_string()])
        .collect();
    run_ok(&args);
    let r = results(&dir);
    let mut rows = csv::Reader::from_reader(r.as_bytes());
    let header = rows.headers().unwrap().clone();
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let recs: Vec<csv::StringRecord> = rows.records().map(|r| r.unwrap()).collect();
    assert_eq!(recs.len(), 2);
    assert_eq!(&recs[0][col("status")], "failed");
    assert!(recs[0][col("error")].contains("the planned path (trajectory.*) cannot be followed"), "{}", &recs[0][col("error")]);
    assert_eq!(&recs[0][col("steps")], "NaN", "nothing was simulated");
    assert_eq!(&recs[1][col("status")], "ok");
    assert_eq!(&recs[1][col("steps")], "200", "steps taken, as comparison.csv and summary.json count them");
}
