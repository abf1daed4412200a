//! Running the real `dualarm` binary from the tests.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;

/// What one invocation gave.
pub struct Out {
    pub code: i32,
    pub stdout: String,
    pub stderr: String,
}

/// Runs `dualarm ARGS` in `cwd` (the test's scratch folder when `None`).
pub fn dualarm_in(cwd: Option<&Path>, args: &[&str]) -> Out {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_dualarm"));
    cmd.args(args).env("RUST_BACKTRACE", "1");
    if let Some(d) = cwd {
        cmd.current_dir(d);
    }
    let o = cmd.output().expect("the dualarm binary runs");
    Out { code: o.status.code().unwrap_or(-1), stdout: String::from_utf8_lossy(&o.stdout).into(), stderr: String::from_utf8_lossy(&o.stderr).into() }
}

/// Runs `dualarm ARGS`.
pub fn dualarm(args: &[&str]) -> Out {
    dualarm_in(None, args)
}

/// A fresh, empty scratch folder for one test.
pub fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("dualarm-cli").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// `path` as a &str.
pub fn s(path: &Path) -> &str {
    path.to_str().expect("a UTF-8 path")
}

/// The figures of a `summary.json`.
pub fn summary(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap()
}
