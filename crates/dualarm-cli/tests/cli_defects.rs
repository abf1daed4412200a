//! One case per defect class of issue 13 ("every bad input and every fault
//! answered"), through the real binary: the exit code, a message naming the
//! key or the file (and no panic, no Rust Debug or type text), no file left
//! half-written (`*.tmp`, `.*.partial-*`), no output folder made for a
//! refused command, and folders left whole (a used `--out`, merge's inputs).

mod cli_support;

use std::path::Path;
use std::process::{Command, Stdio};

use cli_support::{dualarm, s, scratch};

/// A check of a case's folder after the command; `Err` says what is wrong.
type AfterCheck = fn(&Path) -> Result<(), String>;

struct Case {
    /// The defect class: 1–8 of issue 13, 9–21 of issue 21 (see [`CLASSES_21`]).
    class: u8,
    what: &'static str,
    /// Prepares the case in its folder and returns the arguments.
    args: fn(&Path) -> Vec<String>,
    code: i32,
    /// Every one of these appears in stderr.
    names: &'static [&'static str],
    /// A path (relative to the case's folder) that must not exist afterwards.
    absent: Option<&'static str>,
    /// Standard output is /dev/full.
    stdout_full: bool,
    /// A check of the case's folder afterwards (a folder left whole, an input unchanged).
    after: Option<AfterCheck>,
    /// Every one of these appears in stdout.
    stdout_names: &'static [&'static str],
    /// None of these appears in stderr (a wrong hint, a misleading prefix).
    not_names: &'static [&'static str],
}

/// The defaults of a case: exit 0, nothing named, nothing checked.
const CASE: Case =
    Case { class: 0, what: "", args: |_| Vec::new(), code: 0, names: &[], absent: None, stdout_full: false, after: None, stdout_names: &[], not_names: &[] };

fn args(a: &[&str]) -> Vec<String> {
    a.iter().map(|x| x.to_string()).collect()
}

/// A short compare of two variants into `dir/cmp`, for the report cases.
fn compare_into(dir: &Path) -> std::path::PathBuf {
    let out = dir.join("cmp");
    let o = dualarm(&["compare", "--vary", "controller.kind=paper,eq14", "--set", "sim.duration=0.02", "--no-plots", "--out", s(&out)]);
    assert_eq!(o.code, 0, "{}", o.stderr);
    out
}

/// The bytes of every file under `dir`, by path.
fn snapshot(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir(dir).unwrap().flatten() {
        let p = entry.path();
        if p.is_dir() {
            out.extend(snapshot(&p));
        } else {
            out.push((p.display().to_string(), std::fs::read(&p).unwrap()));
        }
    }
    out.sort();
    out
}

fn unchanged(dir: &Path, saved: &str) -> Result<(), String> {
    let before: Vec<(String, Vec<u8>)> = serde_json::from_slice(&std::fs::read(saved).map_err(|e| e.to_string())?).map_err(|e| e.to_string())?;
    if snapshot(dir) == before {
        Ok(())
    } else {
        Err(format!("{} changed", dir.display()))
    }
}

fn save(dir: &Path, to: &Path) {
    std::fs::write(to, serde_json::to_vec(&snapshot(dir)).unwrap()).unwrap();
}

const CASES: &[Case] = &[
    Case {
        class: 1,
        what: "a run of 1e12 steps",
        args: |d| args(&["run", "--set", "sim.duration=1e9", "--out", s(&d.join("r"))]),
        code: 2,
        names: &["sim."],
        absent: Some("r"),
        stdout_full: false,
        after: None,
        ..CASE
    },
    Case {
        class: 1,
        what: "a step of 1e-300 s",
        args: |_| args(&["check", "--set", "sim.dt=1e-300"]),
        code: 2,
        names: &["sim.dt"],
        absent: None,
        stdout_full: false,
        after: None,
        ..CASE
    },
    Case {
        class: 4,
        what: "a run into a folder that holds another run",
        args: |d| {
            let o = dualarm(&["run", "--no-plots", "--set", "sim.duration=0.02", "--out", s(&d.join("r"))]);
            assert_eq!(o.code, 0, "{}", o.stderr);
            save(&d.join("r"), &d.join("before.json"));
            args(&["run", "--set", "sim.duration=0.03", "--out", s(&d.join("r"))])
        },
        code: 2,
        names: &["r", "--force"],
        absent: None,
        stdout_full: false,
        after: Some(|d| unchanged(&d.join("r"), s(&d.join("before.json")))),
        ..CASE
    },
    Case {
        class: 5,
        what: "merge into one of its inputs",
        args: |d| {
            let o = dualarm(&[
                "sweep",
                "--grid",
                "controller.kind=paper,eq14",
                "--set",
                "sim.duration=0.01",
                "--shard",
                "1/1",
                "--no-plots",
                "--out",
                s(&d.join("sh1")),
            ]);
            assert_eq!(o.code, 0, "{}", o.stderr);
            save(&d.join("sh1"), &d.join("before.json"));
            args(&["merge", s(&d.join("sh1")), "--no-plots", "--out", s(&d.join("sh1"))])
        },
        code: 2,
        names: &["sh1"],
        absent: None,
        stdout_full: false,
        after: Some(|d| unchanged(&d.join("sh1"), s(&d.join("before.json")))),
        ..CASE
    },
    Case {
        class: 2,
        what: "a scenario file without end",
        args: |_| args(&["check", "/dev/zero"]),
        code: 2,
        names: &["/dev/zero", "not a regular file"],
        absent: None,
        stdout_full: false,
        after: None,
        ..CASE
    },
    Case {
        class: 2,
        what: "--samples beyond any memory",
        args: |d| args(&["sweep", "--random", "model.deviation=uniform(0,0.5)", "--samples", "10000000000", "--out", s(&d.join("sw"))]),
        code: 2,
        names: &["--samples 10000000000", "10000000 runs"],
        absent: Some("sw"),
        stdout_full: false,
        after: None,
        ..CASE
    },
    Case {
        class: 2,
        what: "an RBF network of 10^7 nodes",
        args: |_| args(&["check", "--set", "controller.rbf.nodes=10000000"]),
        code: 2,
        names: &["controller.rbf.nodes", "10000000", "[1, 10000]"],
        absent: None,
        stdout_full: false,
        after: None,
        ..CASE
    },
    Case {
        class: 2,
        what: "--jobs 100000 for two runs",
        args: |d| {
            args(&["sweep", "--grid", "controller.kind=paper,eq14", "--set", "sim.duration=0.01", "--jobs", "100000", "--no-plots", "--out", s(&d.join("sw"))])
        },
        code: 0,
        names: &["2 runs", "worker threads"],
        absent: None,
        stdout_full: false,
        after: None,
        ..CASE
    },
    Case {
        class: 3,
        what: "a key varied twice in compare",
        args: |d| args(&["compare", "--vary", "object.mass=1,2", "--vary", "object.mass=3", "--out", s(&d.join("c"))]),
        code: 2,
        names: &["--vary", "`object.mass` is given twice"],
        absent: Some("c"),
        stdout_full: false,
        after: None,
        ..CASE
    },
    Case {
        class: 6,
        what: "standard output on a full device",
        args: |_| args(&["keys"]),
        code: 2,
        names: &["standard output", "No space left on device"],
        absent: None,
        stdout_full: true,
        after: None,
        ..CASE
    },
    Case {
        class: 6,
        what: "a figure that cannot be written",
        args: |d| {
            let o = dualarm(&["run", "--no-plots", "--set", "sim.duration=0.02", "--out", s(&d.join("r"))]);
            assert_eq!(o.code, 0, "{}", o.stderr);
            std::fs::create_dir_all(d.join("r/fig4_x.png/blocked")).unwrap();
            args(&["report", s(&d.join("r"))])
        },
        code: 2,
        names: &["fig4_x.png"],
        absent: None,
        stdout_full: false,
        after: None,
        ..CASE
    },
    Case {
        class: 7,
        what: "a number where a name is expected",
        args: |d| {
            std::fs::write(d.join("elbow.toml"), "[arms.left]\nelbow = 1\n").unwrap();
            args(&["check", s(&d.join("elbow.toml"))])
        },
        code: 2,
        names: &["elbow.toml", "arms.left.elbow", "one of: positive, negative"],
        absent: None,
        stdout_full: false,
        after: None,
        ..CASE
    },
    Case {
        class: 7,
        what: "a number where a table is expected",
        args: |_| args(&["check", "--set", "plant.friction=5"]),
        code: 2,
        names: &["plant.friction", "plant.friction.stiffness"],
        absent: None,
        stdout_full: false,
        after: None,
        ..CASE
    },
    Case {
        class: 7,
        what: "an overflowing literal",
        args: |_| args(&["check", "--set", "object.mass=1e999"]),
        code: 2,
        names: &["object.mass=1e999", "not a number"],
        absent: None,
        stdout_full: false,
        after: None,
        ..CASE
    },
    Case {
        class: 7,
        what: "an absurd link mass",
        args: |d| args(&["run", "--set", "arms.left.links[1].mass=1e300", "--out", s(&d.join("r"))]),
        code: 2,
        names: &["arms.left.links[1].mass", "1e300", "kg"],
        absent: Some("r"),
        stdout_full: false,
        after: None,
        ..CASE
    },
    Case {
        class: 7,
        what: "an absurd object mass",
        args: |_| args(&["check", "--set", "object.mass=1e300"]),
        code: 2,
        names: &["object.mass", "1e300", "kg"],
        absent: None,
        stdout_full: false,
        after: None,
        ..CASE
    },
    Case {
        class: 7,
        what: "a squeeze name that does not exist",
        args: |_| args(&["check", "--set", "controller.squeeze=auto-pad"]),
        code: 2,
        names: &["controller.squeeze", "\"auto-forces\""],
        absent: None,
        stdout_full: false,
        after: None,
        ..CASE
    },
    Case {
        class: 8,
        what: "a name no folder can have, in check",
        args: |_| args(&["check", "--set", &format!("name={}", "n".repeat(10_000))]),
        code: 2,
        names: &["name", "10000 characters"],
        absent: None,
        stdout_full: false,
        after: None,
        ..CASE
    },
    Case {
        class: 8,
        what: "a compare folder with a variant deleted",
        args: |d| {
            let cmp = compare_into(d);
            std::fs::remove_dir_all(cmp.join("kind=eq14")).unwrap();
            args(&["report", s(&cmp)])
        },
        code: 2,
        names: &["comparison.csv", "kind=eq14", "missing"],
        absent: Some("cmp/report.html"),
        stdout_full: false,
        after: None,
        ..CASE
    },
    Case {
        class: 8,
        what: "report on a parent of unrelated runs",
        args: |d| {
            for name in ["a", "b"] {
                let o = dualarm(&["run", "--no-plots", "--set", "sim.duration=0.02", "--out", s(&d.join("runs").join(name))]);
                assert_eq!(o.code, 0, "{}", o.stderr);
            }
            args(&["report", s(&d.join("runs"))])
        },
        code: 2,
        names: &["runs", "no comparison.csv"],
        absent: Some("runs/report.html"),
        stdout_full: false,
        after: None,
        ..CASE
    },
];

/// A run folder dualarm wrote at `dir/name`, of 0.02 s.
fn run_into(dir: &Path, name: &str) -> std::path::PathBuf {
    let out = dir.join(name);
    let o = dualarm(&["run", "--no-plots", "--set", "sim.duration=0.02", "--out", s(&out)]);
    assert_eq!(o.code, 0, "{}", o.stderr);
    out
}

/// A user's folder `dir/w` holding `keep.txt`.
fn users_folder(dir: &Path) -> std::path::PathBuf {
    let w = dir.join("w");
    std::fs::create_dir_all(&w).unwrap();
    std::fs::write(w.join("keep.txt"), "mine\n").unwrap();
    w
}

fn keep_kept(d: &Path) -> Result<(), String> {
    match std::fs::read_to_string(d.join("w/keep.txt")) {
        Ok(t) if t == "mine\n" => Ok(()),
        _ => Err("w/keep.txt was deleted or changed".into()),
    }
}

/// The classes of issue 21, by number (each has at least one case in [`CASES_21`]).
const CLASSES_21: &[(u8, &str)] = &[
    (9, "--force replaces a folder dualarm did not write"),
    (10, "--force replaces the working folder or a folder above it"),
    (11, "a sweep writes over a user's results.csv / report.html"),
    (12, "a stale .partial folder of a dead process stays"),
    (13, "report trusts a cut or padded results.csv"),
    (14, "export mjcf drops the torque limit / exits 0 on a full device"),
    (15, "a tampered sweep.json panics or reruns a row that does not exist"),
    (16, "a folder's file is read without a type or size check"),
    (17, "a sweep lock of a live process is taken over"),
    (18, "a valid table called an unknown key; a wrong or partial key list"),
    (19, "a wrong sibling hint; a type error for a bad enum string"),
    (20, "a range that names a value it refuses"),
    (21, "a path error called something else; the `invalid scenario:` prefix"),
];

const CASES_21: &[Case] = &[
    Case {
        class: 9,
        what: "run --force into a user's folder",
        args: |d| args(&["run", "--no-plots", "--force", "--set", "sim.duration=0.02", "--out", s(&users_folder(d))]),
        code: 2,
        names: &["w", "not a run folder that dualarm wrote"],
        after: Some(keep_kept),
        ..CASE
    },
    Case {
        class: 9,
        what: "compare --force into a user's folder",
        args: |d| {
            args(&["compare", "--vary", "controller.kind=paper,eq14", "--set", "sim.duration=0.02", "--no-plots", "--force", "--out", s(&users_folder(d))])
        },
        code: 2,
        names: &["w", "--force"],
        after: Some(keep_kept),
        ..CASE
    },
    Case {
        class: 9,
        what: "run --force over a run of dualarm's own (allowed)",
        args: |d| args(&["run", "--no-plots", "--force", "--set", "sim.duration=0.03", "--out", s(&run_into(d, "r"))]),
        code: 0,
        ..CASE
    },
    Case {
        class: 10,
        what: "run --force into the working folder, itself a run folder",
        args: |d| {
            let r = run_into(d, "r");
            std::fs::write(r.join("keep.txt"), "mine\n").unwrap();
            args(&["run", "--no-plots", "--force", "--set", "sim.duration=0.02", "--out", s(&r)])
        },
        code: 2,
        names: &["r"],
        after: Some(|d| if d.join("r/keep.txt").exists() { Ok(()) } else { Err("r/keep.txt was deleted".into()) }),
        ..CASE
    },
    Case {
        class: 10,
        what: "run --force into the parent of the working folder",
        args: |d| {
            users_folder(d);
            args(&["run", "--no-plots", "--force", "--set", "sim.duration=0.02", "--out", ".."])
        },
        code: 2,
        names: &["..", "--force"],
        after: Some(keep_kept),
        ..CASE
    },
    Case {
        class: 11,
        what: "a sweep into a folder with the user's results.csv and report.html",
        args: |d| {
            let w = users_folder(d);
            std::fs::write(w.join("results.csv"), "my,results\n").unwrap();
            std::fs::write(w.join("report.html"), "<p>mine</p>\n").unwrap();
            save(&w, &d.join("before.json"));
            args(&["sweep", "--grid", "controller.kind=paper,eq14", "--set", "sim.duration=0.01", "--no-plots", "--out", s(&w)])
        },
        code: 2,
        names: &["no sweep.json", "did not write"],
        after: Some(|d| unchanged(&d.join("w"), s(&d.join("before.json")))),
        ..CASE
    },
    Case {
        class: 12,
        what: "a stale partial folder of a dead process beside a new run",
        args: |d| {
            let stale = d.join(".old-run.partial-4000000");
            std::fs::create_dir_all(&stale).unwrap();
            std::fs::write(stale.join("timeseries.csv"), "t\n0\n").unwrap();
            args(&["run", "--no-plots", "--set", "sim.duration=0.02", "--out", s(&d.join("new"))])
        },
        code: 0,
        absent: Some(".old-run.partial-4000000"),
        ..CASE
    },
    Case {
        class: 13,
        what: "report on a sweep whose results.csv is cut inside its header",
        args: |d| {
            let o = dualarm(&["sweep", "--grid", "controller.kind=paper,eq14", "--set", "sim.duration=0.01", "--no-plots", "--out", s(&d.join("sw"))]);
            assert_eq!(o.code, 0, "{}", o.stderr);
            let text = std::fs::read_to_string(d.join("sw/results.csv")).unwrap();
            std::fs::write(d.join("sw/results.csv"), &text[..40]).unwrap();
            args(&["report", s(&d.join("sw"))])
        },
        code: 2,
        names: &["results.csv", "header"],
        absent: Some("sw/report.html"),
        ..CASE
    },
    Case {
        class: 13,
        what: "report on a sweep whose results.csv has rows the sweep never ran",
        args: |d| {
            let o = dualarm(&["sweep", "--grid", "controller.kind=paper,eq14", "--set", "sim.duration=0.01", "--no-plots", "--out", s(&d.join("sw"))]);
            assert_eq!(o.code, 0, "{}", o.stderr);
            let text = std::fs::read_to_string(d.join("sw/results.csv")).unwrap();
            let last = text.lines().last().unwrap().to_string();
            let extra = last.replacen("1,", "7,", 1);
            std::fs::write(d.join("sw/results.csv"), format!("{text}{extra}\n")).unwrap();
            args(&["report", s(&d.join("sw"))])
        },
        code: 2,
        names: &["results.csv", "7"],
        absent: Some("sw/report.html"),
        ..CASE
    },
    Case {
        class: 14,
        what: "export mjcf with a torque limit",
        args: |_| args(&["export", "mjcf", "--set", "actuators.torque_limit=50"]),
        code: 0,
        stdout_names: &["ctrllimited=\"true\"", "ctrlrange=\"-50 50\""],
        ..CASE
    },
    Case {
        class: 14,
        what: "export mjcf with a rate limit it cannot express",
        args: |_| args(&["export", "mjcf", "--set", "actuators.rate_limit=100"]),
        code: 2,
        names: &["actuators.rate_limit"],
        ..CASE
    },
    Case {
        class: 14,
        what: "export mjcf to a full device",
        args: |_| args(&["export", "mjcf"]),
        code: 2,
        names: &["standard output", "No space left on device"],
        stdout_full: true,
        ..CASE
    },
    Case {
        class: 15,
        what: "--rerun of a sweep whose sweep.json says 0 samples",
        args: |d| {
            let o = dualarm(&["sweep", "--grid", "controller.kind=paper,eq14", "--set", "sim.duration=0.01", "--no-plots", "--out", s(&d.join("sw"))]);
            assert_eq!(o.code, 0, "{}", o.stderr);
            let text = std::fs::read_to_string(d.join("sw/sweep.json")).unwrap();
            let mut m: serde_json::Value = serde_json::from_str(&text).unwrap();
            m["samples"] = 0.into();
            std::fs::write(d.join("sw/sweep.json"), m.to_string()).unwrap();
            args(&["sweep", s(&d.join("sw")), "--rerun", "0", "--out", s(&d.join("rr"))])
        },
        code: 2,
        names: &["sweep.json", "samples = 0"],
        absent: Some("rr"),
        ..CASE
    },
    Case {
        class: 15,
        what: "--rerun of a row beyond the sweep after its run count was raised",
        args: |d| {
            let o = dualarm(&["sweep", "--grid", "controller.kind=paper,eq14", "--set", "sim.duration=0.01", "--no-plots", "--out", s(&d.join("sw"))]);
            assert_eq!(o.code, 0, "{}", o.stderr);
            let text = std::fs::read_to_string(d.join("sw/sweep.json")).unwrap();
            let mut m: serde_json::Value = serde_json::from_str(&text).unwrap();
            m["runs"] = 5.into();
            std::fs::write(d.join("sw/sweep.json"), m.to_string()).unwrap();
            args(&["sweep", s(&d.join("sw")), "--rerun", "4", "--out", s(&d.join("rr"))])
        },
        code: 2,
        names: &["sweep.json", "runs = 5", "2 runs"],
        absent: Some("rr"),
        ..CASE
    },
    Case {
        class: 16,
        what: "a run folder whose summary.json is /dev/zero",
        args: |d| {
            let r = run_into(d, "r");
            std::fs::remove_file(r.join("summary.json")).unwrap();
            std::os::unix::fs::symlink("/dev/zero", r.join("summary.json")).unwrap();
            args(&["report", s(&r)])
        },
        code: 2,
        names: &["summary.json", "not a regular file"],
        ..CASE
    },
    Case {
        class: 16,
        what: "a sweep rerun whose scenario file is /dev/zero",
        args: |d| {
            let o = dualarm(&["sweep", "--grid", "controller.kind=paper,eq14", "--set", "sim.duration=0.01", "--no-plots", "--out", s(&d.join("sw"))]);
            assert_eq!(o.code, 0, "{}", o.stderr);
            std::fs::remove_file(d.join("sw/sweep.json")).unwrap();
            std::os::unix::fs::symlink("/dev/zero", d.join("sw/sweep.json")).unwrap();
            args(&["sweep", s(&d.join("sw")), "--rerun", "0", "--out", s(&d.join("rr"))])
        },
        code: 2,
        names: &["sweep.json", "not a regular file"],
        absent: Some("rr"),
        ..CASE
    },
    Case {
        class: 17,
        what: "a sweep into a folder another process holds the lock of",
        args: |d| {
            let sw = d.join("sw");
            std::fs::create_dir_all(&sw).unwrap();
            // this test process holds it, for the rest of its life
            std::mem::forget(dualarm_io::staged::Lock::acquire(&sw).unwrap());
            args(&["sweep", "--grid", "controller.kind=paper,eq14", "--set", "sim.duration=0.01", "--no-plots", "--out", s(&sw)])
        },
        code: 2,
        names: &["sw", "in use by process"],
        absent: Some("sw/results.csv"),
        ..CASE
    },
    Case {
        class: 17,
        what: "a stale lock naming a live unrelated process (pid 1)",
        args: |d| {
            let sw = d.join("sw");
            std::fs::create_dir_all(&sw).unwrap();
            std::fs::write(sw.join(".lock"), "1\n").unwrap();
            args(&["sweep", "--grid", "controller.kind=paper,eq14", "--set", "sim.duration=0.01", "--no-plots", "--out", s(&sw)])
        },
        code: 0,
        after: Some(|d| if d.join("sw/results.csv").exists() { Ok(()) } else { Err("the sweep did not run".into()) }),
        ..CASE
    },
    Case {
        class: 18,
        what: "a value for the sensors table",
        args: |_| args(&["check", "--set", "sensors=1"]),
        code: 2,
        names: &["sensors", "expected a table", "sensors.encoder_counts"],
        not_names: &["unknown key"],
        ..CASE
    },
    Case {
        class: 18,
        what: "a value for the actuators table",
        args: |_| args(&["check", "--set", "actuators=1"]),
        code: 2,
        names: &["actuators", "expected a table", "actuators.torque_limit"],
        not_names: &["unknown key"],
        ..CASE
    },
    Case {
        class: 18,
        what: "a value for the adaptation table",
        args: |_| args(&["check", "--set", "controller.adaptation=1"]),
        code: 2,
        names: &["controller.adaptation", "expected a table"],
        not_names: &["unknown key"],
        ..CASE
    },
    Case {
        class: 18,
        what: "a value for the sim table lists all its keys",
        args: |_| args(&["check", "--set", "sim=1"]),
        code: 2,
        names: &["sim.duration", "sim.dt", "sim.record_every", "sim.integrator", "sim.seed", "sim.initial_offset"],
        ..CASE
    },
    Case {
        class: 19,
        what: "a near miss under trajectory",
        args: |_| args(&["check", "--set", "trajectory.speed=1"]),
        code: 2,
        names: &["trajectory.speed", "trajectory.duration"],
        not_names: &["sim.seed"],
        ..CASE
    },
    Case {
        class: 19,
        what: "a bad integrator name",
        args: |_| args(&["check", "--set", "sim.integrator=abc"]),
        code: 2,
        names: &["sim.integrator", "\"abc\"", "rk4", "ros2"],
        not_names: &["another type"],
        ..CASE
    },
    Case {
        class: 19,
        what: "a bad velocity sensor name",
        args: |_| args(&["check", "--set", "sensors.velocity=abc"]),
        code: 2,
        names: &["sensors.velocity", "\"abc\""],
        not_names: &["another type"],
        ..CASE
    },
    Case {
        class: 20,
        what: "a deviation of -1",
        args: |_| args(&["check", "--set", "model.deviation=-1"]),
        code: 2,
        names: &["model.deviation", "-0.99"],
        not_names: &["[-1,"],
        ..CASE
    },
    Case {
        class: 21,
        what: "--out under a file",
        args: |d| {
            std::fs::write(d.join("file"), "x").unwrap();
            args(&["run", "--no-plots", "--set", "sim.duration=0.02", "--out", s(&d.join("file/sub"))])
        },
        code: 2,
        names: &["file", "is a file"],
        not_names: &["in use", "invalid scenario"],
        ..CASE
    },
    Case {
        class: 21,
        what: "a bad --vary argument",
        args: |d| args(&["compare", "--vary", "controller.kind", "--out", s(&d.join("c"))]),
        code: 2,
        names: &["--vary"],
        not_names: &["invalid scenario"],
        absent: Some("c"),
        ..CASE
    },
];

fn temporary_files(dir: &Path, found: &mut Vec<String>) {
    for entry in std::fs::read_dir(dir).unwrap().flatten() {
        let p = entry.path();
        if p.is_dir() {
            temporary_files(&p, found);
        } else if p.file_name().is_some_and(|n| n.to_string_lossy().contains(".tmp")) {
            found.push(p.display().to_string());
        }
        if p.file_name().is_some_and(|n| n.to_string_lossy().contains(".partial")) {
            found.push(p.display().to_string());
        }
    }
}

#[test]
fn every_defect_class_is_answered_with_its_exit_code_and_a_message_naming_it() {
    let mut failures = Vec::new();
    for (i, case) in CASES.iter().chain(CASES_21).enumerate() {
        let dir = scratch(&format!("defects/{i}"));
        let argv = (case.args)(&dir);
        let mut cmd = Command::new(env!("CARGO_BIN_EXE_dualarm"));
        cmd.args(&argv).current_dir(&dir).env("RUST_BACKTRACE", "1");
        if case.stdout_full {
            cmd.stdout(Stdio::from(std::fs::File::create("/dev/full").unwrap()));
        }
        let o = cmd.output().unwrap();
        let (code, stderr) = (o.status.code().unwrap_or(-1), String::from_utf8_lossy(&o.stderr).into_owned());
        let mut wrong = Vec::new();
        if code != case.code {
            wrong.push(format!("exit {code}, expected {}", case.code));
        }
        wrong.extend(case.names.iter().filter(|n| !stderr.contains(*n)).map(|n| format!("stderr does not name {n:?}")));
        let stdout = String::from_utf8_lossy(&o.stdout);
        wrong.extend(case.stdout_names.iter().filter(|n| !stdout.contains(*n)).map(|n| format!("stdout does not hold {n:?}")));
        wrong.extend(case.not_names.iter().filter(|n| stderr.contains(*n)).map(|n| format!("stderr says {n:?}")));
        for internal in ["panicked", "backtrace", "Os {", "kind:", "struct ", "unit variant", " f64"] {
            if stderr.contains(internal) {
                wrong.push(format!("stderr shows {internal:?}"));
            }
        }
        if case.code == 2 && stderr.lines().filter(|l| l.starts_with("error: ")).count() != 1 {
            wrong.push("not exactly one error line".into());
        }
        if let Some(p) = case.absent {
            if dir.join(p).exists() {
                wrong.push(format!("{p} was written"));
            }
        }
        if let Some(check) = case.after {
            if let Err(e) = check(&dir) {
                wrong.push(e);
            }
        }
        let mut tmp = Vec::new();
        temporary_files(&dir, &mut tmp);
        if !tmp.is_empty() {
            wrong.push(format!("half-written files left: {tmp:?}"));
        }
        if !wrong.is_empty() {
            let shown: Vec<String> = argv.iter().map(|a| if a.len() > 60 { format!("{}...", &a[..60]) } else { a.clone() }).collect();
            failures.push(format!("class {} ({}): dualarm {shown:?}\n  {}\n  stderr: {stderr}", case.class, case.what, wrong.join("; ")));
        }
    }
    let classes: std::collections::BTreeSet<u8> = CASES.iter().chain(CASES_21).map(|c| c.class).collect();
    assert!(failures.is_empty(), "{} of {} cases failed:\n{}", failures.len(), CASES.len() + CASES_21.len(), failures.join("\n"));
    assert!((1..=8).all(|c| classes.contains(&c)), "a class of issue 13 without a case: {classes:?}");
    let without: Vec<&str> = CLASSES_21.iter().filter(|(c, _)| !classes.contains(c)).map(|(_, what)| *what).collect();
    assert!(without.is_empty(), "classes of issue 21 without a case: {without:?}");
}

#[test]
fn long_vary_values_make_valid_bounded_folders() {
    let dir = scratch("defects_long_vary");
    let tiny = format!("0.{}1", "0".repeat(300));
    let out = dir.join("c");
    let o = dualarm(&["compare", "--vary", &format!("sim.initial_offset=[{tiny},0,0],[0,0,0]"), "--set", "sim.duration=0.02", "--no-plots", "--out", s(&out)]);
    assert_eq!(o.code, 0, "{}", o.stderr);
    let names: Vec<String> =
        std::fs::read_dir(&out).unwrap().flatten().filter(|e| e.path().is_dir()).map(|e| e.file_name().to_string_lossy().into_owned()).collect();
    assert_eq!(names.len(), 2, "{names:?}");
    assert!(names.iter().all(|n| n.len() <= 120), "{names:?}");
    let o = dualarm(&["report", s(&out)]);
    assert_eq!(o.code, 0, "{}", o.stderr);
}
