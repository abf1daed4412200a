//! `dualarm robot URDF`: the report of the library's `inspect` on stdout
//! (text or one JSON object), and every bad input one line on stderr with
//! exit code 2. On a URDF written here (a 3R arm, joints along y, links
//! along x), so the test needs no robot package.

use std::path::{Path, PathBuf};
use std::process::Command;

struct Out {
    code: i32,
    stdout: String,
    stderr: String,
}

fn dualarm(args: &[&str]) -> Out {
    let o = Command::new(env!("CARGO_BIN_EXE_dualarm")).args(args).output().expect("the dualarm binary runs");
    Out { code: o.status.code().unwrap_or(-1), stdout: String::from_utf8_lossy(&o.stdout).into(), stderr: String::from_utf8_lossy(&o.stderr).into() }
}

/// base -> link0 -> link1 -> link2 -> tool (fixed), joints about y.
fn arm_urdf(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("robot-command");
    std::fs::create_dir_all(&dir).unwrap();
    let mut s = String::from("<robot name=\"arm3\">\n  <link name=\"base\"/>\n  <link name=\"tool\"/>\n");
    for (k, (l, m)) in [(1.0, 1.5), (0.8, 1.2), (0.6, 1.0)].iter().enumerate() {
        let i = m * l * l / 12.0;
        s += &format!("  <link name=\"link{k}\"><inertial><origin xyz=\"{} 0 0\"/><mass value=\"{m}\"/><inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"{i}\" iyz=\"0\" izz=\"{i}\"/></inertial></link>\n", l / 2.0);
        let parent = if k == 0 { "base".to_string() } else { format!("link{}", k - 1) };
        let x = [0.0, 1.0, 0.8][k];
        s += &format!("  <joint name=\"q{k}\" type=\"revolute\"><parent link=\"{parent}\"/><child link=\"link{k}\"/><origin xyz=\"{x} 0 0\"/><axis xyz=\"0 1 0\"/><limit lower=\"-3\" upper=\"3\" effort=\"50\" velocity=\"2\"/></joint>\n");
    }
    s += "  <joint name=\"tool_joint\" type=\"fixed\"><parent link=\"link2\"/><child link=\"tool\"/><origin xyz=\"0.6 0 0\"/></joint>\n</robot>\n";
    let p = dir.join(name);
    std::fs::write(&p, s).unwrap();
    p
}

#[test]
fn json_report_has_the_keys_and_the_physics() {
    let urdf = arm_urdf("json.urdf");
    let o = dualarm(&["robot", urdf.to_str().unwrap(), "--tip", "tool", "--json"]);
    assert_eq!(o.code, 0, "{}", o.stderr);
    let v: serde_json::Value = serde_json::from_str(&o.stdout).expect("one JSON object");
    let joints = v["joints"].as_array().unwrap();
    assert_eq!(joints.len(), 3);
    assert_eq!(joints[1]["name"], "q1");
    assert_eq!(joints[1]["type"], "revolute");
    assert_eq!(joints[1]["lower"], -3.0);
    // at q = 0 the tool is at x = 2.4 m, axes aligned with the base's
    let t: Vec<f64> = v["tip"]["translation"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    assert!((t[0] - 2.4).abs() < 1e-12 && t[1].abs() < 1e-12 && t[2].abs() < 1e-12, "{t:?}");
    assert_eq!(v["tip"]["rotation"][0][0], 1.0);
    let m = v["mass_matrix"].as_array().unwrap();
    assert_eq!(m.len(), 3);
    for i in 0..3 {
        for j in 0..3 {
            assert_eq!(m[i][j], m[j][i], "M symmetric");
        }
    }
    // M_33 = I_3 + m_3 r_3² = m l²/3 for the last rod
    assert!((m[2][2].as_f64().unwrap() - 1.0 * 0.36 / 3.0).abs() < 1e-12);
    // gravity (−9.81 along z) on horizontal links about +y: the torque holding the arm
    // at joint 3 is −m_3 g r_3 (a rod along +x turned by gravity about +y by +m g r)
    let g = v["gravity"].as_array().unwrap();
    assert!((g[2].as_f64().unwrap() + 1.0 * 9.81 * 0.3).abs() < 1e-12, "{g:?}");
    // the printed report is the library's, byte for byte
    let lib = dualarm_spatial::inspect::inspect(&urdf, None, Some("tool"), None).unwrap();
    assert_eq!(o.stdout, lib.json() + "\n");
}

#[test]
fn text_report_names_the_joints_and_q_moves_the_tip() {
    let urdf = arm_urdf("text.urdf");
    let o = dualarm(&["robot", urdf.to_str().unwrap(), "--tip", "tool", "--q", "-1.5707963267948966,0,0"]);
    assert_eq!(o.code, 0, "{}", o.stderr);
    for name in ["q0", "q1", "q2", "link2", "tool", "mass matrix", "gravity"] {
        assert!(o.stdout.contains(name), "{name} missing from:\n{}", o.stdout);
    }
    // turned by −90° about y, the arm points up: the tool at z = 2.4 m
    let o = dualarm(&["robot", urdf.to_str().unwrap(), "--tip", "tool", "--q=-1.5707963267948966,0,0", "--json"]);
    let v: serde_json::Value = serde_json::from_str(&o.stdout).unwrap();
    assert!((v["tip"]["translation"][2].as_f64().unwrap() - 2.4).abs() < 1e-12);
}

#[test]
fn bad_inputs_get_one_line_and_exit_code_2() {
    let urdf = arm_urdf("bad.urdf");
    let u = urdf.to_str().unwrap();
    let cases: [(&[&str], &str); 6] = [
        (&["robot", u, "--q", "0,0"], "q has 2 values; the chain base -> link2 has 3 joints (q0, q1, q2)"),
        (&["robot", u, "--q", "0,abc,0"], "q[1] = \"abc\": expected a finite number"),
        (&["robot", u, "--q", "0,inf,0"], "q[1] = \"inf\""),
        (&["robot", u, "--tip", "hand"], "no link named \"hand\" (the tip link asked for)"),
        (&["robot", u, "--base", "link1", "--tip", "link0"], "not below the base link \"link1\""),
        (&["robot", "/nonexistent/arm.urdf"], "/nonexistent/arm.urdf: the file: cannot be read"),
    ];
    for (args, expected) in cases {
        let o = dualarm(args);
        assert_eq!(o.code, 2, "{args:?}: {}", o.stderr);
        assert!(o.stdout.is_empty(), "{args:?} printed {}", o.stdout);
        assert_eq!(o.stderr.lines().count(), 1, "{args:?}: one line, got {}", o.stderr);
        assert!(o.stderr.contains(expected), "{args:?}: expected {expected:?} in {}", o.stderr);
    }
    // a file that is not URDF names the file and the element
    let bad = urdf.with_file_name("not-urdf.urdf");
    std::fs::write(&bad, "<robot name=\"x\"><link name=\"a\"/><joint name=\"j\" type=\"ball\"><parent link=\"a\"/><child link=\"a\"/></joint></robot>")
        .unwrap();
    let o = dualarm(&["robot", bad.to_str().unwrap()]);
    assert_eq!(o.code, 2);
    assert!(o.stderr.contains("not-urdf.urdf: <joint name=\"j\"> (line 1): unknown joint type \"ball\""), "{}", o.stderr);
}
