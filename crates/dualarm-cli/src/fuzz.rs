//! Fuzzing the inputs a user controls, in process: generated TOML documents
//! (built from the key registry, with wrong types, absurd and overflowing
//! numbers, unknown keys, broken syntax, and byte-level mutations of the
//! reference file), `--set` arguments, and whole `dualarm sweep` / `compare`
//! command lines, driven through the same functions the binary calls (clap's
//! parser, `dualarm_io::scenario::resolve`, `run::prepare`, `sweep::prepare`,
//! `Vary::parse`). Every input must end in a value or in one error message
//! that speaks of keys and values (no panic, no Rust type names).
//!
//! `DUALARM_FUZZ_CASES=N` sets the number of inputs of each test (default
//! 300, a few seconds); `cargo test -p dualarm-cli --bin dualarm fuzz`.

use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};

use clap::Parser;

use crate::{Cli, Command};

fn cases() -> u32 {
    std::env::var("DUALARM_FUZZ_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(300)
}

fn runner() -> TestRunner {
    TestRunner::new(Config { cases: cases(), failure_persistence: None, max_shrink_iters: 2000, ..Config::default() })
}

/// A key: one of the registry's (with an index for `[k]`), a prefix of one,
/// a near miss, or noise.
fn key() -> impl Strategy<Value = String> {
    let known: Vec<&'static str> = dualarm_io::keys::KEYS.iter().map(|k| k.path).collect();
    let known2 = known.clone();
    prop_oneof![
        6 => (proptest::sample::select(known.clone()), 0usize..5).prop_map(|(k, i)| k.replace("[k]", &format!("[{i}]"))),
        1 => proptest::sample::select(known2).prop_map(|k| k.rsplit_once('.').map_or(k.to_string(), |(p, _)| p.replace("[k]", "[0]"))),
        1 => (proptest::sample::select(known), any::<proptest::sample::Index>(), any::<char>()).prop_map(|(k, i, c)| {
            let mut s: Vec<char> = k.chars().collect();
            let at = i.index(s.len());
            s[at] = c;
            s.into_iter().collect()
        }),
        1 => "[a-z_.\\[\\]0-9]{0,20}",
    ]
}

/// A value as TOML text: numbers of every size (and ones TOML cannot hold),
/// names, strings, arrays, inline tables, noise.
fn value() -> impl Strategy<Value = String> {
    let names = proptest::sample::select(vec![
        "\"paper\"",
        "\"eq14\"",
        "\"off\"",
        "\"auto\"",
        "\"auto-forces\"",
        "\"auto-pad\"",
        "\"negative\"",
        "\"positive\"",
        "\"rigid\"",
        "\"friction\"",
        "\"split\"",
        "\"\"",
        "paper",
        "friction",
    ]);
    let extreme = proptest::sample::select(vec![
        "0",
        "-0.0",
        "1e-300",
        "1e300",
        "1e999",
        "-1e999",
        "nan",
        "inf",
        "-inf",
        "1e4",
        "1e-9",
        "10000",
        "10001",
        "10000000",
        "99999999999999999999",
        "-1",
        "3",
    ]);
    let number =
        prop_oneof![any::<f64>().prop_map(|v| format!("{v:?}")), (-1e3f64..1e3).prop_map(|v| format!("{v:?}")), any::<i64>().prop_map(|v| v.to_string()),];
    let leaf = prop_oneof![4 => number, 3 => extreme.prop_map(String::from), 2 => names.prop_map(String::from), 1 => any::<bool>().prop_map(|b| b.to_string()), 1 => "\"[ -~]{0,12}\"", 1 => "[ -~]{0,8}"];
    leaf.prop_recursive(2, 8, 4, |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..5).prop_map(|v| format!("[{}]", v.join(", "))),
            prop::collection::vec(("[a-z_]{1,8}", inner), 0..3)
                .prop_map(|v| format!("{{ {} }}", v.iter().map(|(k, x)| format!("{k} = {x}")).collect::<Vec<_>>().join(", "))),
        ]
    })
}

/// A scenario document: lines of `dotted.key = value`, table headers
/// (`[sim]`, `[[arms.left.links]]`), and noise; or the reference file with
/// bytes changed.
fn document() -> impl Strategy<Value = String> {
    let line = prop_oneof![
        6 => (key(), value()).prop_map(|(k, v)| match k.split_once('[') {
            // TOML has no indices in dotted keys: index paths become [[...]] sections
            Some((table, rest)) => {
                let field = rest.split_once("].").map_or("mass", |(_, f)| f).to_string();
                format!("[[{}]]\n{field} = {v}", table.trim_end_matches('.'))
            }
            None => format!("{k} = {v}"),
        }),
        1 => key().prop_map(|k| format!("[{}]", k.split('[').next().unwrap_or(""))),
        1 => "[ -~]{0,30}",
    ];
    let reference = dualarm_io::scenario::PAPER_TOML.as_bytes().to_vec();
    let n = reference.len();
    prop_oneof![
        4 => prop::collection::vec(line, 0..8).prop_map(|l| l.join("\n")),
        1 => prop::collection::vec((0..n, any::<u8>()), 1..6).prop_map(move |edits| {
            let mut b = reference.clone();
            for (at, byte) in edits {
                b[at] = byte;
            }
            String::from_utf8_lossy(&b).into_owned()
        }),
    ]
}

/// A `--set KEY=VALUE` argument (sometimes without `=`).
fn set_arg() -> impl Strategy<Value = String> {
    prop_oneof![8 => (key(), value()).prop_map(|(k, v)| format!("{k}={v}")), 1 => key(), 1 => "[ -~]{0,20}"]
}

/// An error message a user may see: not empty, and naming values, not Rust
/// types (main prints it on one line, control characters escaped:
/// `output::one_line`).
fn check_message(what: &str, input: &str, message: &str) -> Result<(), TestCaseError> {
    prop_assert!(!message.trim().is_empty(), "{what}: empty message for {input:?}");
    // (an input that itself holds such a word, a key `i64`, may be quoted back)
    if what != "clap" && !dualarm_io::scenario::is_internal_message(input) {
        prop_assert!(!dualarm_io::scenario::is_internal_message(message), "{what}: a message naming Rust types for {input:?}: {message}");
    }
    Ok(())
}

/// Resolves and validates a document with `--set`s as `dualarm check` does.
fn check_scenario(doc: &str, sets: &[String]) -> Result<(), TestCaseError> {
    let input = format!("{doc:?} --set {sets:?}");
    match dualarm_io::scenario::resolve(doc, "fuzz.toml", Some("fuzz"), sets) {
        Err(e) => check_message("resolve", &input, &e.to_string()),
        Ok(s) => match dualarm_study::prepare(&s) {
            Err(e) => check_message("prepare", &input, &e.to_string()),
            Ok(_) => Ok(()),
        },
    }
}

#[test]
fn scenario_documents_and_sets_never_panic() {
    let start = std::time::Instant::now();
    let strategy = (document(), prop::collection::vec(set_arg(), 0..4));
    runner().run(&strategy, |(doc, sets)| check_scenario(&doc, &sets)).unwrap();
    crate::output::errln!("fuzz: {} scenario inputs in {:.1} s", cases(), start.elapsed().as_secs_f64());
}

/// A `dualarm sweep` or `compare` command line: grid, random, samples, jobs,
/// shard and sets, each well formed or not.
fn command_line() -> impl Strategy<Value = Vec<String>> {
    let values = prop::collection::vec(value(), 0..4).prop_map(|v| v.join(","));
    let grid = (key(), values).prop_map(|(k, v)| format!("{k}={v}"));
    let bound = prop_oneof![(-10.0f64..10.0).prop_map(|v| format!("{v}")), Just("inf".to_string()), Just("nan".to_string()), "[ -~]{0,4}"];
    let random = (key(), bound.clone(), bound).prop_map(|(k, a, b)| format!("{k}=uniform({a},{b})"));
    let count = prop_oneof![
        Just("0".to_string()),
        Just("1".to_string()),
        Just("100000".to_string()),
        Just("10000000000".to_string()),
        Just("18446744073709551616".to_string()),
        Just("-3".to_string()),
        (0u64..50).prop_map(|v| v.to_string())
    ];
    let shard = prop_oneof![(0u64..5, 0u64..5).prop_map(|(k, n)| format!("{k}/{n}")), "[ -~]{0,5}"];
    let opt = |flag: &'static str, s: BoxedStrategy<String>| prop::option::of(s).prop_map(move |v| v.map(|v| vec![flag.to_string(), v]).unwrap_or_default());
    (
        any::<bool>(),
        prop::collection::vec(grid, 0..3),
        prop::collection::vec(random, 0..3),
        opt("--samples", count.clone().boxed()),
        opt("--jobs", count.boxed()),
        opt("--shard", shard.boxed()),
        prop::collection::vec(set_arg(), 0..3),
    )
        .prop_map(|(sweep, grid, random, samples, jobs, shard, sets)| {
            let mut argv = vec!["dualarm".to_string(), if sweep { "sweep" } else { "compare" }.to_string()];
            for g in grid {
                argv.extend([if sweep { "--grid" } else { "--vary" }.to_string(), g]);
            }
            if sweep {
                for r in random {
                    argv.extend(["--random".to_string(), r]);
                }
                argv.extend(samples.into_iter().chain(jobs).chain(shard));
            }
            for s in sets {
                argv.extend(["--set".to_string(), s]);
            }
            argv
        })
}

/// Parses and checks a command line as the binary does, writing nothing:
/// sweep's checks up to its output folder; compare's key checks and its
/// grid of combinations.
fn check_command_line(argv: &[String]) -> Result<(), TestCaseError> {
    let input = argv.join(" ");
    let cli = match Cli::try_parse_from(argv) {
        Err(e) => return check_message("clap", &input, &e.to_string()),
        Ok(c) => c,
    };
    let result: Result<(), String> = match &cli.command {
        Command::Sweep(a) => crate::commands::sweep::prepare(a).map(drop).map_err(|e| e.to_string()),
        Command::Compare(a) => (|| {
            use dualarm_io::grid::{combinations, refuse_repeated_keys, Vary};
            use dualarm_study::compare::MAX_COMPARE_RUNS;
            let varies = a.varies.iter().map(|v| Vary::parse(v)).collect::<Result<Vec<_>, _>>()?;
            refuse_repeated_keys(&varies.iter().map(|v| v.key.clone()).collect::<Vec<_>>(), "--vary")?;
            let combos = combinations(&varies, MAX_COMPARE_RUNS)?;
            for combo in combos.iter().take(4) {
                let sets: Vec<String> = a.scenario.sets.iter().cloned().chain(combo.iter().map(|(k, v)| format!("{k}={v}"))).collect();
                dualarm_io::scenario::resolve(dualarm_io::scenario::PAPER_TOML, "built-in", None, &sets)?;
            }
            Ok(())
        })()
        .map_err(|e: dualarm_io::ConfigError| e.to_string()),
        _ => Ok(()),
    };
    match result {
        Err(m) => check_message("command", &input, &m),
        Ok(()) => Ok(()),
    }
}

#[test]
fn sweep_and_compare_command_lines_never_panic() {
    let start = std::time::Instant::now();
    runner().run(&command_line(), |argv| check_command_line(&argv)).unwrap();
    crate::output::errln!("fuzz: {} command lines in {:.1} s", cases(), start.elapsed().as_secs_f64());
}

/// The defects of issue 13 that the generators must keep reaching.
#[test]
fn the_known_hostile_inputs_are_answered() {
    let sets = |s: &[&str]| s.iter().map(|x| x.to_string()).collect::<Vec<_>>();
    for set in ["controller.rbf.nodes=10000000", "arms.left.links[0].mass=1e300", "object.mass=1e300", "object.mass=1e999", "sim=1", "plant.friction=5"] {
        let e = dualarm_io::scenario::resolve("", "t", None, &sets(&[set]))
            .map_err(|e| e.to_string())
            .and_then(|s| dualarm_study::prepare(&s).map(drop).map_err(|e| e.to_string()));
        let key = set.split('=').next().unwrap_or_default().split('[').next().unwrap_or_default();
        let e = e.expect_err(set);
        assert!(e.contains(key) && !dualarm_io::scenario::is_internal_message(&e), "{set}: {e}");
    }
    let argv = |s: &str| s.split(' ').map(String::from).collect::<Vec<_>>();
    let Command::Sweep(a) = Cli::try_parse_from(argv("dualarm sweep --grid controller.kind=paper --samples 10000000000")).unwrap().command else {
        panic!("a sweep")
    };
    assert!(crate::commands::sweep::prepare(&a).is_err_and(|e| e.to_string().contains("--samples 10000000000")));
    let Command::Compare(a) = Cli::try_parse_from(argv("dualarm compare --vary object.mass=1,2 --vary object.mass=3")).unwrap().command else {
        panic!("a compare")
    };
    let keys: Vec<String> = a.varies.iter().map(|v| dualarm_io::grid::Vary::parse(v).unwrap().key).collect();
    assert!(dualarm_io::grid::refuse_repeated_keys(&keys, "--vary").is_err_and(|e| e.to_string().contains("object.mass")));
}
