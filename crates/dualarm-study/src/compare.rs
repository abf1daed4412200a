//! A comparison: every combination of the varied values (the grid of
//! [`dualarm_io::grid`], first key slowest), each prepared before anything
//! runs, then run in parallel into its own run folder inside one comparison
//! folder with `comparison.csv` (every figure of each run) and its report.
//! The folder is built aside and put in place when whole.

use std::path::{Path, PathBuf};

use dualarm::Experiment;
use dualarm_io::compare_folder::{write_comparison, ComparisonRow};
use dualarm_io::grid::{combinations, folder_name, refuse_repeated_keys, Vary};
use dualarm_io::run_folder::RunOutcome;
use dualarm_io::ConfigError;
use dualarm_report::{ReportFiles, Window};
use rayon::prelude::*;

use crate::source::ScenarioSource;
use crate::StudyError;

/// Most runs of one comparison (each writes a run folder of a few MB and they
/// are prepared together; larger grids are a sweep's job).
pub const MAX_COMPARE_RUNS: usize = 1000;

/// A comparison, checked: every combination built and its path checked.
#[derive(Debug)]
pub struct PreparedCompare {
    /// The varied keys and values.
    pub varies: Vec<Vary>,
    /// The scenario before the varied values.
    pub base: dualarm::Scenario,
    runs: Vec<Planned>,
}

#[derive(Debug)]
struct Planned {
    combo: Vec<(String, String)>,
    folder: String,
    experiment: Experiment,
}

impl PreparedCompare {
    /// Number of runs.
    pub fn len(&self) -> usize {
        self.runs.len()
    }

    /// Whether there is no run (never: a comparison varies at least one key).
    pub fn is_empty(&self) -> bool {
        self.runs.is_empty()
    }
}

/// Checks a comparison of `source` over the `--vary KEY=V1,V2,...` arguments
/// `varies`: each parsed, no key given twice, at most [`MAX_COMPARE_RUNS`]
/// combinations, each one prepared ([`crate::prepare`]); nothing is written.
pub fn prepare_compare(source: &ScenarioSource, varies: &[String]) -> Result<PreparedCompare, StudyError> {
    if varies.is_empty() {
        return Err(StudyError::invalid("nothing to compare: give at least one --vary KEY=V1,V2,..."));
    }
    let varies = varies.iter().map(|v| Vary::parse(v)).collect::<Result<Vec<_>, _>>()?;
    refuse_repeated_keys(&varies.iter().map(|v| v.key.clone()).collect::<Vec<_>>(), "--vary")?;
    let combos = combinations(&varies, MAX_COMPARE_RUNS)?;
    let base = source.scenario()?;
    let mut runs: Vec<Planned> = Vec::with_capacity(combos.len());
    for combo in combos {
        let sets: Vec<String> = combo.iter().map(|(k, v)| format!("{k}={v}")).collect();
        let label = sets.join(", ");
        let within = |e: ConfigError| ConfigError::Argument(format!("combination {label}: {e}"));
        let scenario = source.resolve(&sets).map_err(within)?;
        let experiment = crate::prepare(&scenario).map_err(within)?.experiment;
        let mut folder = folder_name(&combo);
        if runs.iter().any(|r| r.folder == folder) {
            folder = format!("{folder}-{}", runs.len() + 1);
        }
        runs.push(Planned { combo, folder, experiment });
    }
    Ok(PreparedCompare { varies, base, runs })
}

/// One run of a comparison.
#[derive(Debug)]
pub struct CompareRun {
    /// Its (key, value) settings.
    pub combo: Vec<(String, String)>,
    /// Its folder's name inside the comparison's.
    pub folder: String,
    /// What it produced.
    pub outcome: RunOutcome,
}

/// A comparison in its folder.
#[derive(Debug)]
pub struct CompareOutcome {
    /// The comparison's folder, in place.
    pub dir: PathBuf,
    /// Its runs, in combination order.
    pub runs: Vec<CompareRun>,
    /// The overlay figures and report.html, when asked for.
    pub report: Option<ReportFiles>,
}

/// Runs a prepared comparison into `target` (in parallel on rayon's pool),
/// refused when `target` holds files unless `replace`; its report (the time
/// plots' window) when `report` is given. The folder is put in place when
/// every run, `comparison.csv` and the report are written.
pub fn run_compare(prepared: PreparedCompare, target: &Path, replace: bool, report: Option<Option<Window>>) -> Result<CompareOutcome, StudyError> {
    if replace && dualarm_io::staged::in_use(target) {
        // --force replaces a comparison folder dualarm wrote, nothing else
        dualarm_io::compare_folder::replaceable_compare(target)
            .map_err(|why| StudyError::invalid(format!("--force {}: {why}; --force replaces only a comparison folder dualarm wrote", target.display())))?;
    }
    let staged = dualarm_io::staged::Staged::create(target, replace)?;
    let dir = staged.path().to_path_buf();
    let keys: Vec<String> = prepared.varies.iter().map(|v| v.key.clone()).collect();
    let results: Vec<Result<CompareRun, StudyError>> = prepared
        .runs
        .into_par_iter()
        .map(|p| {
            let outcome = dualarm_io::run_folder::run_experiment(p.experiment, &dir.join(&p.folder), false)?.commit()?;
            Ok(CompareRun { combo: p.combo, folder: p.folder, outcome })
        })
        .collect();
    let mut runs = results.into_iter().collect::<Result<Vec<_>, _>>()?;
    let rows: Vec<ComparisonRow> = runs.iter().map(row).collect();
    write_comparison(&dir, &keys, &rows)?;
    let files = match report {
        None => None,
        Some(window) => {
            let labelled: Vec<(String, PathBuf)> = runs.iter().map(|r| (r.folder.clone(), dir.join(&r.folder))).collect();
            Some(dualarm_report::write_compare_report(&dir, &labelled, window)?)
        }
    };
    let dir = staged.commit()?;
    for r in &mut runs {
        r.outcome.dir = dir.join(&r.folder);
    }
    let files = files.map(|f| crate::run::relocate(f, &dir));
    Ok(CompareOutcome { dir, runs, report: files })
}

/// The `comparison.csv` row of a run.
fn row(r: &CompareRun) -> ComparisonRow {
    let o = &r.outcome;
    ComparisonRow {
        values: r.combo.iter().map(|(_, v)| v.clone()).collect(),
        run: r.folder.clone(),
        status: o.status().to_string(),
        figures: dualarm_io::figures::values(&o.figures()).iter().map(|v| v.csv()).collect(),
        error: o.error.as_ref().map(|e| e.to_string()).unwrap_or_default(),
    }
}
