//! Where the tests find the robot descriptions (PyPI `example-robot-data`)
//! and the Python with Pinocchio and MuJoCo (the test venv of
//! scripts/setup/30-python.sh). A test that needs them and does not find
//! them fails with one line saying what to install: it never passes without them.
#![allow(dead_code)]

pub mod chain;

use std::path::{Path, PathBuf};
use std::process::Command;

/// What to do when the venv or the robots are missing.
pub const INSTALL: &str = "the spatial tests need Pinocchio, MuJoCo and example-robot-data in the test venv: \
     run scripts/setup/30-python.sh (scripts/test.sh does; it installs pin==4.1.0, example-robot-data==6.0.0 \
     and mujoco==3.17.0 into target/py-venv), or set DUALARM_PYTHON_VENV to a venv that has them and \
     DUALARM_ROBOTS to example-robot-data's robots folder";

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The venv's Python: `$DUALARM_PYTHON_VENV/bin/python`, else target/py-venv's.
pub fn python() -> PathBuf {
    let venv = match std::env::var_os("DUALARM_PYTHON_VENV") {
        Some(v) => PathBuf::from(v),
        None => workspace().join("target/py-venv"),
    };
    let p = venv.join("bin/python");
    assert!(p.is_file(), "no Python at {}: {INSTALL}", p.display());
    p
}

/// example-robot-data's `robots` folder: `$DUALARM_ROBOTS` (scripts/test.sh
/// exports it), else the venv's `site-packages/cmeel.prefix/share/example-robot-data/robots`.
pub fn robots() -> PathBuf {
    if let Some(r) = std::env::var_os("DUALARM_ROBOTS") {
        let r = PathBuf::from(r);
        assert!(r.is_dir(), "DUALARM_ROBOTS = {} is not a folder; {INSTALL}", r.display());
        return r;
    }
    let out = Command::new(python())
        .args(["-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"])
        .output()
        .unwrap_or_else(|e| panic!("cannot run the venv's Python: {e}; {INSTALL}"));
    let site = String::from_utf8_lossy(&out.stdout).trim().to_string();
    let r = Path::new(&site).join("cmeel.prefix/share/example-robot-data/robots");
    assert!(r.is_dir(), "example-robot-data not found at {}: {INSTALL}", r.display());
    r
}

/// A URDF of example-robot-data, e.g. `panda_description/urdf/panda.urdf`.
pub fn robot(relative: &str) -> PathBuf {
    let p = robots().join(relative);
    assert!(p.is_file(), "{} is missing: {INSTALL}", p.display());
    p
}

/// One arm of a robot description: the file and the chain.
#[derive(Debug, Clone, Copy)]
pub struct Case {
    /// Short name for tables.
    pub name: &'static str,
    /// Path under the robots folder.
    pub urdf: &'static str,
    /// Base link.
    pub base: &'static str,
    /// Tip link.
    pub tip: &'static str,
}

/// The robots the peers are compared on.
pub const CASES: [Case; 4] = [
    Case { name: "Panda", urdf: "panda_description/urdf/panda.urdf", base: "panda_link0", tip: "panda_hand" },
    Case { name: "UR5", urdf: "ur_description/urdf/ur5_robot.urdf", base: "world", tip: "tool0" },
    Case { name: "Baxter right arm", urdf: "baxter_description/urdf/baxter.urdf", base: "torso", tip: "right_hand_link" },
    Case { name: "TIAGo dual left arm + torso lift", urdf: "tiago_description/robots/tiago_dual.urdf", base: "base_footprint", tip: "arm_left_tool_link" },
];

/// Runs tests/reference.py on `case` (`count` samples from `seed`, the first
/// `mujoco` of them also through MuJoCo) and returns its JSON.
pub fn reference(case: &Case, seed: u64, count: usize, mujoco: usize) -> serde_json::Value {
    let urdf = robot(case.urdf);
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("reference-{}-{seed}-{count}.json", case.name.replace(' ', "_")));
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/reference.py");
    let run = Command::new(python())
        .arg(&script)
        .arg(&urdf)
        .args([case.base, case.tip, &seed.to_string(), &count.to_string()])
        .arg(&out)
        .arg(mujoco.to_string())
        .output()
        .unwrap_or_else(|e| panic!("cannot run {}: {e}; {INSTALL}", script.display()));
    assert!(
        run.status.success(),
        "tests/reference.py failed on {} ({}): {}",
        case.name,
        urdf.display(),
        String::from_utf8_lossy(&run.stderr).lines().last().unwrap_or("")
    );
    let text = std::fs::read_to_string(&out).unwrap();
    serde_json::from_str(&text).unwrap()
}

/// A JSON array of numbers.
pub fn floats(v: &serde_json::Value) -> Vec<f64> {
    v.as_array().expect("an array").iter().map(|x| x.as_f64().expect("a number")).collect()
}

/// `max |a − b|`.
pub fn max_abs(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
}

/// `max |a − b| / max |b|`.
pub fn max_rel(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().map(|x| x.abs()).fold(0.0, f64::max).max(f64::MIN_POSITIVE);
    max_abs(a, b) / scale
}
