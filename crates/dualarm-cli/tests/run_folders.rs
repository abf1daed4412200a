//! Run folders hold one whole run, or are visibly incomplete: the library's
//! writer gives the CLI's bytes; a used --out is refused unless --force, which
//! replaces it whole; a kill leaves the old run or the new one; decimation
//! thins the rows, not the figures; sweeps lock their folder; merge never
//! writes its inputs.

mod cli_support;

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

use cli_support::{dualarm, s, scratch, summary};

fn read(p: &Path) -> Vec<u8> {
    std::fs::read(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// summary.json without what differs between two runs of one scenario.
fn stable_summary(dir: &Path) -> serde_json::Value {
    let mut v = summary(dir);
    let m = v.as_object_mut().unwrap();
    m.remove("wall_time_s");
    m.remove("run_id");
    v
}

fn names(dir: &Path) -> Vec<String> {
    let mut n: Vec<String> = std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().into_string().unwrap()).collect();
    n.sort();
    n
}

#[test]
fn the_library_writers_folder_equals_the_clis_run_byte_for_byte_and_report_accepts_it() {
    let dir = scratch("lib_vs_cli");
    let cli = dir.join("cli");
    let o = dualarm(&["run", "--set", "sim.duration=0.4", "--set", "controller.kind=eq14", "--out", s(&cli), "--no-plots"]);
    assert_eq!(o.code, 0, "{}", o.stderr);

    let mut scenario = dualarm::Scenario::default();
    for set in ["sim.duration=0.4", "controller.kind=eq14"] {
        dualarm_io::scenario::apply_set(&mut scenario, set).unwrap();
    }
    let lib = dir.join("lib");
    let mut ex = scenario.build().unwrap();
    // the experiment's scenario holds the step the run takes, as the CLI writes it
    let mut writer = dualarm_io::run_folder::RunWriter::create(&lib, &ex, false).unwrap();
    let result = ex.run(&mut writer);
    let outcome = writer.finish(&result, 0.0).unwrap().commit().unwrap();
    assert_eq!(outcome.dir, lib);
    assert_eq!((outcome.rows, outcome.steps), (401, 400));

    for f in ["timeseries.csv", "scenario.toml"] {
        assert!(read(&cli.join(f)) == read(&lib.join(f)), "{f} differs between the library's writer and dualarm run");
    }
    assert_eq!(stable_summary(&cli), stable_summary(&lib));
    assert_eq!(names(&dir), ["cli", "lib"], "no partial folder left beside them");
    let r = dualarm(&["report", s(&lib)]);
    assert_eq!(r.code, 0, "{}", r.stderr);
}

#[test]
fn a_used_out_is_refused_unless_force_which_replaces_it_whole() {
    let dir = scratch("force");
    let out = dir.join("r");
    assert_eq!(dualarm(&["run", "--set", "sim.duration=0.1", "--out", s(&out)]).code, 0);
    assert!(out.join("report.html").exists());
    let old = summary(&out)["run_id"].clone();

    let o = dualarm(&["run", "--set", "sim.duration=0.2", "--out", s(&out), "--no-plots"]);
    assert_eq!(o.code, 2);
    assert!(o.stderr.contains("in use") && o.stderr.contains("--force"), "{}", o.stderr);
    assert_eq!(summary(&out)["run_id"], old, "the refused run touched nothing");

    let o = dualarm(&["run", "--set", "sim.duration=0.2", "--out", s(&out), "--no-plots", "--force"]);
    assert_eq!(o.code, 0, "{}", o.stderr);
    assert_ne!(summary(&out)["run_id"], old);
    assert_eq!(names(&out), ["scenario.toml", "summary.json", "timeseries.csv"], "the old report and figures went with the old run");
    assert_eq!(names(&dir), ["r"]);

    // compare folders alike
    let cmp = dir.join("cmp");
    let args = ["compare", "--vary", "model.deviation=0,0.3", "--set", "sim.duration=0.05", "--no-plots", "--out", s(&cmp)];
    assert_eq!(dualarm(&args).code, 0);
    let o = dualarm(&args);
    assert_eq!(o.code, 2);
    assert!(o.stderr.contains("in use"), "{}", o.stderr);
    let mut forced = args.to_vec();
    forced.push("--force");
    assert_eq!(dualarm(&forced).code, 0);
    assert_eq!(names(&dir), ["cmp", "r"]);
}

fn partial_siblings(dir: &Path) -> Vec<String> {
    names(dir).into_iter().filter(|n| n.contains(".partial-")).collect()
}

#[test]
fn a_run_killed_while_replacing_a_folder_leaves_the_old_run_whole_then_the_rerun_the_new_one() {
    let dir = scratch("kill");
    let out = dir.join("r");
    assert_eq!(dualarm(&["run", "--set", "sim.duration=0.2", "--out", s(&out), "--no-plots"]).code, 0);
    let old = summary(&out);

    // a long run into the same folder, killed once it is writing rows
    let mut child = Command::new(env!("CARGO_BIN_EXE_dualarm"))
        .args(["run", "--set", "sim.duration=600", "--set", "sim.dt=1e-3", "--out", s(&out), "--no-plots", "--force"])
        .stdout(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let partial = dir.join(format!(".r.partial-{}", child.id()));
    let start = Instant::now();
    while std::fs::metadata(partial.join("timeseries.csv")).map(|m| m.len()).unwrap_or(0) < 200_000 {
        assert!(start.elapsed() < Duration::from_secs(60), "the run never started writing");
        std::thread::sleep(Duration::from_millis(20));
    }
    child.kill().unwrap();
    child.wait().unwrap();

    assert_eq!(summary(&out), old, "the old run is untouched");
    assert_eq!(names(&out), ["scenario.toml", "summary.json", "timeseries.csv"]);
    let r = dualarm(&["report", s(&out)]);
    assert_eq!(r.code, 0, "the old run is whole: {}", r.stderr);
    assert_eq!(partial_siblings(&dir), [partial.file_name().unwrap().to_str().unwrap()], "one visibly incomplete sibling");

    // run again: the new run replaces the old one whole and the stale partial folder goes
    assert_eq!(dualarm(&["run", "--set", "sim.duration=0.3", "--out", s(&out), "--no-plots", "--force"]).code, 0);
    let new = summary(&out);
    assert_ne!(new["run_id"], old["run_id"]);
    assert_eq!(new["steps"], 300);
    assert!(partial_siblings(&dir).is_empty(), "{:?}", names(&dir));
    assert_eq!(dualarm(&["report", s(&out)]).code, 0);
}

#[test]
fn recording_every_kth_step_thins_the_rows_but_not_the_figures() {
    let dir = scratch("decimate");
    let (full, thin) = (dir.join("full"), dir.join("thin"));
    assert_eq!(dualarm(&["run", "--set", "sim.duration=0.1", "--out", s(&full), "--no-plots"]).code, 0);
    let o = dualarm(&["run", "--set", "sim.duration=0.1", "--set", "sim.record_every=7", "--out", s(&thin), "--no-plots"]);
    assert_eq!(o.code, 0, "{}", o.stderr);
    let rows = |d: &PathBuf| String::from_utf8(read(&d.join("timeseries.csv"))).unwrap().lines().skip(1).map(String::from).collect::<Vec<_>>();
    let (f, t) = (rows(&full), rows(&thin));
    assert_eq!(f.len(), 101);
    // steps 0, 7, ..., 98 and the end, 100: each the same row as the full record's
    let want: Vec<String> = (0..=14).map(|k| f[7 * k].clone()).chain([f[100].clone()]).collect();
    assert_eq!(t, want);
    let (sf, st) = (summary(&full), summary(&thin));
    for k in ["max_abs_error", "final_abs_error", "min_normal_force", "max_abs_torque", "steps", "samples"] {
        assert_eq!(sf[k], st[k], "{k}: the figures cover every step whatever the recording");
    }
    assert_eq!((st["rows"].as_u64(), st["record_every"].as_u64()), (Some(16), Some(7)));
}

#[test]
fn check_states_the_output_size_and_refuses_runs_that_cannot_be_met() {
    let o = dualarm(&["check"]);
    assert_eq!(o.code, 0, "{}", o.stderr);
    assert!(o.stdout.contains("records 3001 samples") && o.stdout.contains("MB"), "{}", o.stdout);
    let o = dualarm(&["check", "--set", "sim.dt=1e-300"]);
    assert_eq!(o.code, 2);
    assert!(o.stderr.contains("sim.dt") && o.stderr.contains("1e-300"), "{}", o.stderr);
    let o = dualarm(&["check", "--set", "sim.duration=1e9"]);
    assert_eq!(o.code, 2);
    assert!(o.stderr.contains("sim.dt") || o.stderr.contains("sim.duration"), "{}", o.stderr);
    let o = dualarm(&["check", "--set", "sim.duration=1e5"]);
    assert_eq!(o.code, 2);
    assert!(o.stderr.contains("sim.record_every >="), "{}", o.stderr);
    let o = dualarm(&["check", "--set", "sim.duration=1e5", "--set", "sim.record_every=100"]);
    assert_eq!(o.code, 0, "{}", o.stderr);
    let o = dualarm(&["check", "--set", "sim.record_every=0"]);
    assert_eq!(o.code, 2);
    assert!(o.stderr.contains("sim.record_every"), "{}", o.stderr);
}

#[test]
fn a_second_sweep_into_a_locked_folder_is_refused() {
    let dir = scratch("sweep_lock");
    let out = dir.join("sw");
    std::fs::create_dir_all(&out).unwrap();
    // a live process (this test) holds the folder's lock
    let held = dualarm_io::staged::Lock::acquire(&out).unwrap();
    let args = ["sweep", "--grid", "model.deviation=0,0.3", "--set", "sim.duration=0.05", "--no-plots", "--out", s(&out)];
    let o = dualarm(&args);
    assert_eq!(o.code, 2);
    assert!(o.stderr.contains(&format!("process {}", std::process::id())), "{}", o.stderr);
    assert!(!out.join("journal.csv").exists(), "the refused sweep ran nothing");
    drop(held);
    // a lock file left by a process that is gone is taken over, and released at the end
    std::fs::write(out.join(".lock"), "4294967294\n").unwrap();
    let o = dualarm(&args);
    assert_eq!(o.code, 0, "{}", o.stderr);
    assert!(!out.join(".lock").exists());
}

#[test]
fn merge_never_writes_into_its_inputs() {
    let dir = scratch("merge_ro");
    let shard = |k: usize| dir.join(format!("s{k}"));
    for k in 1..=2 {
        let o = dualarm(&[
            "sweep",
            "--grid",
            "model.deviation=0,0.3",
            "--set",
            "sim.duration=0.05",
            "--no-plots",
            "--shard",
            &format!("{k}/2"),
            "--out",
            s(&shard(k)),
        ]);
        assert_eq!(o.code, 0, "{}", o.stderr);
    }
    let before: Vec<Vec<u8>> = ["sweep.json", "journal.csv", "results.csv"].iter().map(|f| read(&shard(1).join(f))).collect();
    let o = dualarm(&["merge", s(&shard(1)), s(&shard(2)), "--out", s(&shard(1)), "--no-plots"]);
    assert_eq!(o.code, 2);
    assert!(o.stderr.contains("is one of the inputs"), "{}", o.stderr);
    // a torn last line of an input journal: merge refuses (the shard is unfinished) and leaves the file as it was
    let journal = shard(2).join("journal.csv");
    let mut torn = read(&journal);
    torn.truncate(torn.len() - 3);
    let lines_before = torn.iter().filter(|b| **b == b'\n').count();
    std::fs::write(&journal, &torn).unwrap();
    let o = dualarm(&["merge", s(&shard(1)), s(&shard(2)), "--out", s(&dir.join("m")), "--no-plots"]);
    assert_eq!(o.code, 2, "{}", o.stdout);
    assert_eq!(read(&journal), torn, "the input journal is untouched");
    assert!(lines_before < 2);
    let after: Vec<Vec<u8>> = ["sweep.json", "journal.csv", "results.csv"].iter().map(|f| read(&shard(1).join(f))).collect();
    assert!(before == after);
}
