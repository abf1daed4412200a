//! Files of the dualarm simulator, for every front end (the `dualarm` command
//! line, the Python bindings, a Rust user's own program).
//!
//! - [`scenario`]: scenario files. A (partial) TOML document laid over the
//!   reference scenario key by key, then `--set KEY=VALUE` overrides, then
//!   deserialised into a [`dualarm::Scenario`]; unknown keys are reported
//!   with their dotted path and the nearest known key.
//! - [`keys`]: the registry of every scenario key, with its unit and meaning.
//! - [`path`]: dotted key paths (`arms.left.links[1].mass`).
//! - [`reference`]: the reference scenario as shipped (`scenarios/paper.toml`).
//! - [`run_folder`]: a run's folder (`timeseries.csv` streamed as the run
//!   goes, `summary.json`, `scenario.toml`), from the CLI or from user code.
//! - [`staged`], [`folder`]: folders that never mix two runs (built aside,
//!   renamed into place), locks, names.
//! - [`read`]: files read back from folders, each a regular file of bounded size.
//! - [`figures`]: the figures of a run in one table (summary.json, both CSV
//!   tables, the command line's table, Python).
//! - [`grid`]: the varied keys, random draws and shards of a comparison or a
//!   sweep, and the plan that numbers its runs.
//! - [`compare_folder`], [`sweep_folder`]: the files of a comparison
//!   (`comparison.csv`) and of a sweep (`sweep.json`, `journal.csv`, `results.csv`).
//!
//! The modules depend downhill: `path` and `reference` on nothing here, `keys`
//! on those, `scenario` on all three; `folder`, `staged`, then `run_folder`.
//!
//! ```
//! // a partial scenario: everything it leaves out takes the reference value
//! let s = dualarm_io::scenario::from_toml_str("[sim]\nduration = 1.5\n", Some("short")).unwrap();
//! assert_eq!(s.sim.duration, 1.5);
//! assert_eq!(s.sim.dt, dualarm::Scenario::default().sim.dt);
//! assert_eq!(s.name, "short");
//!
//! // an unknown key is refused with the nearest known one
//! let e = dualarm_io::scenario::from_toml_str("[sim]\ndurration = 1\n", None).unwrap_err();
//! assert!(e.to_string().contains("did you mean `sim.duration`?"));
//! ```

pub mod compare_folder;
pub mod figures;
pub mod folder;
pub mod grid;
pub mod keys;
pub mod path;
pub mod read;
pub mod reference;
pub mod run_folder;
pub mod scenario;
pub mod staged;
pub mod sweep_folder;

pub use scenario::ConfigError;
