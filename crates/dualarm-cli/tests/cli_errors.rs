//! Bad input is answered with one clear message and exit code 2, never a
//! panic: a table of bad scenario files, `--set`s, `--vary`s and output folders.

mod cli_support;

use cli_support::{dualarm, s, scratch};

struct Case {
    /// What is wrong.
    what: &'static str,
    /// File name and content of a scenario file to write first (its path replaces `{file}` in args).
    file: Option<(&'static str, &'static str)>,
    args: &'static [&'static str],
    /// Every one of these must appear in stderr (the offending key, value or line).
    names: &'static [&'static str],
}

const SHORT: &str = "sim.duration=0.05";

const CASES: &[Case] = &[
    Case {
        what: "malformed TOML",
        file: Some(("broken.toml", "name = \"x\"\n[sim]\ndt = = 1e-3\n")),
        args: &["run", "{file}"],
        names: &["broken.toml:3:6", "malformed TOML"],
    },
    Case { what: "unterminated table header", file: Some(("header.toml", "[sim\ndt = 1\n")), args: &["check", "{file}"], names: &["header.toml:1:"] },
    Case {
        what: "unknown key in a file",
        file: Some(("typo.toml", "[controller.rbf]\nwo = 3\n")),
        args: &["run", "{file}"],
        names: &["controller.rbf.wo", "did you mean `controller.rbf.w0`"],
    },
    Case { what: "key at the wrong level", file: Some(("level.toml", "dt = 1e-4\n")), args: &["check", "{file}"], names: &["`dt`", "sim.dt"] },
    Case {
        what: "unknown key inside a link",
        file: Some(("link.toml", "[[arms.left.links]]\nmas = 2\n")),
        args: &["check", "{file}"],
        names: &["arms.left.links[0].mas", "arms.left.links[0].mass"],
    },
    Case { what: "unknown key by --set", file: None, args: &["run", "--set", "sim.dtt=1e-4"], names: &["sim.dtt", "sim.dt"] },
    Case {
        what: "wrong type in a file",
        file: Some(("type.toml", "[object]\nmass = \"heavy\"\n")),
        args: &["run", "{file}"],
        names: &["object.mass", "heavy"],
    },
    Case { what: "wrong type by --set", file: None, args: &["run", "--set", "sim.dt=fast"], names: &["sim.dt", "fast"] },
    Case { what: "wrong array length", file: None, args: &["check", "--set", "sim.initial_offset=[0.01,0]"], names: &["sim.initial_offset"] },
    Case {
        what: "unknown controller kind",
        file: None,
        args: &["run", "--set", "controller.kind=pid"],
        names: &["controller.kind", "pid", "paper, paper-no-nn, eq14, computed-torque, passive"],
    },
    Case { what: "unknown plant kind", file: None, args: &["check", "--set", "plant.kind=soft"], names: &["plant.kind", "soft"] },
    Case { what: "zero link length", file: None, args: &["run", "--set", "arms.left.links[1].length=0"], names: &["arms.left.links[1].length"] },
    Case { what: "negative link mass", file: None, args: &["run", "--set", "arms.right.links[0].mass=-1.5"], names: &["arms.right.links[0].mass", "-1.5"] },
    Case { what: "zero link inertia", file: None, args: &["check", "--set", "arms.left.links[2].inertia=0"], names: &["arms.left.links[2].inertia"] },
    Case { what: "zero object inertia", file: None, args: &["check", "--set", "object.inertia=0"], names: &["object.inertia"] },
    Case { what: "dt = 0", file: None, args: &["run", "--set", "sim.dt=0"], names: &["sim.dt"] },
    Case { what: "negative duration", file: None, args: &["run", "--set", "sim.duration=-1"], names: &["sim.duration"] },
    Case {
        what: "dt longer than the duration",
        file: None,
        args: &["run", "--set", "sim.dt=0.5", "--set", "sim.duration=0.1"],
        names: &["sim.dt", "sim.duration"],
    },
    Case { what: "deviation <= -1", file: None, args: &["run", "--set", "model.deviation=-1"], names: &["model.deviation"] },
    Case { what: "NaN", file: None, args: &["run", "--set", "gravity=nan"], names: &["gravity", "NaN"] },
    Case { what: "infinity in a gain", file: None, args: &["check", "--set", "controller.gains.ks=[15,15,inf,15,15,15]"], names: &["controller.gains.ks"] },
    Case { what: "infinity in the path", file: None, args: &["check", "--set", "trajectory.end=[1.2,inf,0]"], names: &["trajectory.end[1]"] },
    Case {
        what: "unreachable trajectory",
        file: None,
        args: &["run", "--set", "trajectory.end=[1.2,3.5,0]"],
        names: &["planned path", "t = ", "cannot reach"],
    },
    Case { what: "unreachable start", file: None, args: &["check", "--set", "sim.initial_offset=[2,0,0]"], names: &["sim.initial_offset", "cannot reach"] },
    Case { what: "link index out of range", file: None, args: &["run", "--set", "arms.left.links[5].mass=1"], names: &["arms.left.links", "index 5"] },
    Case { what: "--set without =", file: None, args: &["run", "--set", "sim.dt"], names: &["--set sim.dt", "KEY=VALUE"] },
    Case { what: "malformed --set key", file: None, args: &["run", "--set", "sim..dt=1"], names: &["sim..dt"] },
    Case { what: "missing scenario file", file: None, args: &["run", "no-such-scenario.toml"], names: &["no-such-scenario.toml"] },
    Case {
        what: "bad --vary value",
        file: None,
        args: &["compare", "--vary", "controller.kind=paper,pdi", "--set", SHORT],
        names: &["controller.kind=pdi", "computed-torque"],
    },
    Case { what: "--vary of an unknown key", file: None, args: &["compare", "--vary", "controller.gain=1,2"], names: &["controller.gain", "controller.gains"] },
];

#[test]
fn every_bad_input_gets_one_message_naming_it_and_exit_code_2() {
    assert!(CASES.len() >= 15);
    let dir = scratch("bad_inputs");
    let mut failures = Vec::new();
    for case in CASES {
        let file = case.file.map(|(name, text)| {
            let p = dir.join(name);
            std::fs::write(&p, text).unwrap();
            p
        });
        let args: Vec<&str> = case.args.iter().map(|a| if *a == "{file}" { s(file.as_ref().unwrap()) } else { a }).collect();
        let out = dualarm(&args);
        let lines: Vec<&str> = out.stderr.lines().collect();
        let ok = out.code == 2
            && !out.stderr.contains("panicked")
            && !out.stderr.contains("backtrace")
            && lines.len() == 1
            && lines[0].starts_with("error: ")
            && case.names.iter().all(|n| out.stderr.contains(n));
        if !ok {
            failures.push(format!("{}: dualarm {:?}\n  exit {}\n  stderr: {}", case.what, args, out.code, out.stderr));
        }
    }
    assert!(failures.is_empty(), "{} of {} cases failed:\n{}", failures.len(), CASES.len(), failures.join("\n"));
}

#[test]
fn an_output_folder_that_cannot_be_written_is_a_configuration_error() {
    let dir = scratch("unwritable");
    let blocker = dir.join("a-file");
    std::fs::write(&blocker, "not a folder").unwrap();
    let out_dir = blocker.join("run");
    for cmd in
        [&["run", "--set", SHORT, "--out", s(&out_dir)][..], &["compare", "--vary", "controller.kind=eq14,passive", "--set", SHORT, "--out", s(&out_dir)]]
    {
        let out = dualarm(cmd);
        assert_eq!(out.code, 2, "{cmd:?}: {}", out.stderr);
        assert!(out.stderr.contains(s(&out_dir)) && !out.stderr.contains("panicked"), "{}", out.stderr);
    }
}

#[test]
fn a_config_error_writes_nothing() {
    let dir = scratch("nothing_written");
    let out = dualarm(&["run", "--set", "sim.dt=-1", "--out", s(&dir.join("out"))]);
    assert_eq!(out.code, 2);
    assert!(!dir.join("out").exists());
}
