use super::*;

fn sets(s: &[&str]) -> Vec<String> {
    s.iter().map(|x| x.to_string()).collect()
}

#[test]
fn shipped_paper_toml_is_the_reference_scenario_with_every_key() {
    // strict: the file alone, without the merge over the reference
    let strict: Scenario = toml::from_str(PAPER_TOML).expect("scenarios/paper.toml must hold every key of Scenario (add the new ones, with comments)");
    assert_eq!(strict, Scenario::default(), "scenarios/paper.toml must equal Scenario::default()");
    let shipped: Vec<String> = crate::keys::leaves(&Value::Table(PAPER_TOML.parse().unwrap())).into_iter().map(|(p, _)| p).collect();
    let reference: Vec<String> = crate::keys::leaves(&reference_value()).into_iter().map(|(p, _)| p).collect();
    let missing: Vec<&String> = reference.iter().filter(|p| !shipped.contains(p)).collect();
    assert!(missing.is_empty(), "keys of Scenario::default() that scenarios/paper.toml leaves out: {missing:?}");
    assert_eq!(load(None, &[]).unwrap(), Scenario::default());
}

#[test]
fn resolved_scenario_round_trips_through_its_toml() {
    let s = resolve("", "t", None, &sets(&["sim.initial_offset=[0.01,0,0]", "controller.kind=eq14", "object.inertia=0.05"])).unwrap();
    assert_eq!(s.sim.initial_offset, [0.01, 0.0, 0.0]);
    assert_eq!(s.object.inertia, Some(0.05));
    let again = resolve(&to_toml(&s), "t", None, &[]).unwrap();
    assert_eq!(again, s);
}

#[test]
fn partial_files_and_sets_reach_nested_and_indexed_keys() {
    let text = "[sim]\nduration = 1\n[[arms.left.links]]\n[[arms.left.links]]\nmass = 2.5\n[[arms.left.links]]\n";
    let s = resolve(text, "t", Some("mine"), &sets(&["arms.right.links[2].length=0.65", "controller.rbf.nodes=10"])).unwrap();
    assert_eq!(s.name, "mine");
    assert_eq!(s.sim.duration, 1.0);
    assert_eq!(s.arms.left.links[1].mass, 2.5);
    assert_eq!(s.arms.left.links[0], Scenario::default().arms.left.links[0]);
    assert_eq!(s.arms.right.links[2].length, 0.65);
    assert_eq!(s.controller.rbf.nodes, 10);
}

#[test]
fn set_values_are_toml_literals_or_strings() {
    assert_eq!(parse_literal("3").unwrap(), Value::Integer(3));
    assert_eq!(parse_literal("1e-4").unwrap(), Value::Float(1e-4));
    assert_eq!(parse_literal("eq14").unwrap(), Value::String("eq14".into()));
    assert_eq!(parse_literal("\"x y\"").unwrap(), Value::String("x y".into()));
    assert!(parse_literal("[0.01,0,0]").unwrap().is_array());
}

#[test]
fn unknown_keys_name_the_path_and_the_nearest_key() {
    let e = resolve("[controller.rbf]\nwo = 3\n", "f.toml", None, &[]).unwrap_err().to_string();
    assert!(e.contains("controller.rbf.wo") && e.contains("controller.rbf.w0"), "{e}");
    let e = resolve("dt = 1e-3\n", "f.toml", None, &[]).unwrap_err().to_string();
    assert!(e.contains("`dt`") && e.contains("sim.dt"), "{e}");
    let e = resolve("[[arms.left.links]]\nmas = 1\n", "f.toml", None, &[]).unwrap_err().to_string();
    assert!(e.contains("arms.left.links[0].mas") && e.contains("arms.left.links[0].mass"), "{e}");
    let e = resolve("", "f.toml", None, &sets(&["sim.dtt=1"])).unwrap_err().to_string();
    assert!(e.contains("sim.dtt") && e.contains("sim.dt"), "{e}");
}

#[test]
fn wrong_types_name_the_key_and_the_origin() {
    let e = resolve("[sim]\ndt = \"fast\"\n", "f.toml", None, &[]).unwrap_err().to_string();
    assert!(e.starts_with("f.toml") && e.contains("sim.dt"), "{e}");
    let e = resolve("", "f.toml", None, &sets(&["controller.kind=eq15"])).unwrap_err().to_string();
    assert!(e.contains("--set controller.kind=eq15") && e.contains("computed-torque"), "{e}");
}

#[test]
fn malformed_toml_gives_line_and_column() {
    let e = resolve("name = \"x\"\n[sim]\ndt = = 3\n", "f.toml", None, &[]).unwrap_err();
    match e {
        ConfigError::Parse { line, column, .. } => assert_eq!((line, column), (3, 6)),
        other => panic!("expected a parse error, got {other}"),
    }
}

#[test]
fn a_table_value_merges_into_its_table_and_is_checked_for_unknown_keys() {
    let s = resolve("", "t", None, &sets(&["sim={ dt = 1e-4 }"])).unwrap();
    assert_eq!((s.sim.dt, s.sim.duration), (Some(1e-4), 3.0));
    let e = resolve("", "t", None, &sets(&["sim={ dt = 1e-4, durration = 2 }"])).unwrap_err().to_string();
    assert!(e.contains("sim.durration") && e.contains("sim.duration"), "{e}");
}

#[test]
fn later_sets_override_earlier_ones_and_the_file() {
    let s = resolve("[sim]\ndt = 2e-3\n", "t", None, &sets(&["sim.dt=5e-4", "sim.dt=2.5e-4"])).unwrap();
    assert_eq!(s.sim.dt, Some(2.5e-4));
}

#[test]
fn numbers_toml_cannot_hold_are_refused_not_taken_as_strings() {
    for raw in ["1e999", "-1e999", "99999999999999999999"] {
        let e = parse_literal(raw).unwrap_err();
        assert!(e.contains(raw) && e.contains("1.8e308"), "{e}");
    }
    assert_eq!(parse_literal("1e308").unwrap(), Value::Float(1e308));
    assert_eq!(parse_literal("1e-999").unwrap(), Value::Float(0.0));
    assert_eq!(parse_literal("e5").unwrap(), Value::String("e5".into()));
    let e = resolve("[controller.rbf]\nnodes = 99999999999999999999\n", "t.toml", None, &[]).unwrap_err().to_string();
    assert!(e.starts_with("t.toml:2:9: malformed TOML: a whole number beyond 64 bits"), "{e}");
    let e = resolve("", "t", None, &sets(&["object.mass=1e999"])).unwrap_err().to_string();
    assert!(e.contains("--set object.mass=1e999") && e.contains("not a number"), "{e}");
}

#[test]
fn type_errors_speak_of_values_not_rust_types() {
    let e = resolve("[arms.left]\nelbow = 1\n", "t.toml", None, &[]).unwrap_err().to_string();
    assert_eq!(e, "t.toml: `arms.left.elbow` = 1: expected one of: positive, negative");
    for (set, key) in [("sim=1", "sim.duration"), ("plant.friction=5", "plant.friction.stiffness")] {
        let e = resolve("", "t", None, &sets(&[set])).unwrap_err().to_string();
        assert!(e.contains(key) && !e.contains("struct"), "{e}");
    }
}

#[test]
fn a_scenario_file_is_read_only_up_to_its_size_limit() {
    // a device is refused before it is read (it could be read forever)
    let e = load(Some(std::path::Path::new("/dev/zero")), &[]).unwrap_err().to_string();
    assert!(e.contains("/dev/zero") && e.contains("not a regular file"), "{e}");
    let big = std::env::temp_dir().join(format!("dualarm-io-big-{}.toml", std::process::id()));
    std::fs::write(&big, vec![b'#'; (MAX_FILE_BYTES + 1) as usize]).unwrap();
    let e = load(Some(&big), &[]).unwrap_err().to_string();
    std::fs::remove_file(&big).unwrap();
    assert!(e.contains("larger than 1024 kB"), "{e}");
}

#[test]
fn optional_tables_and_keys_are_named_as_such() {
    // a valid table given a single value: what it holds, not "unknown key"
    for (set, key) in
        [("sensors=1", "sensors.encoder_counts"), ("actuators=1", "actuators.torque_limit"), ("controller.adaptation=1", "controller.adaptation.sigma")]
    {
        let e = resolve("", "t", None, &sets(&[set])).unwrap_err().to_string();
        assert!(!e.contains("unknown key") && e.contains("a table") && e.contains(key), "{set}: {e}");
    }
    // every key of a table, the optional ones too
    let e = resolve("", "t", None, &sets(&["sim=1"])).unwrap_err().to_string();
    assert!(e.contains("sim.duration") && e.contains("sim.dt") && e.contains("sim.integrator") && e.contains("sim.seed"), "{e}");
    // an optional enumerated key names its values
    let e = resolve("", "t", None, &sets(&["sensors.velocity=bogus"])).unwrap_err().to_string();
    assert!(e.contains("`sensors.velocity`") && e.contains("exact") && e.contains("filtered"), "{e}");
    let e = resolve("", "t", None, &sets(&["sim.integrator=bogus"])).unwrap_err().to_string();
    assert!(e.contains("`sim.integrator`") && e.contains("rk4") && e.contains("ros2"), "{e}");
    // inside a known table, its keys, not a near name elsewhere
    let e = resolve("", "t", None, &sets(&["trajectory.speed=1"])).unwrap_err().to_string();
    assert!(!e.contains("sim.seed") && e.contains("trajectory.duration"), "{e}");
}
