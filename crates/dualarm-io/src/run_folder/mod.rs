//! A run folder, written as the run goes: `scenario.toml` (the resolved
//! scenario, first, so an unwritable folder is found before simulating),
//! `timeseries.csv` (one row per recorded sample, streamed to disk: memory
//! does not grow with the run) and `summary.json` (figures computed sample by
//! sample, nothing stored). The folder is built as `.NAME.partial-PID` beside
//! its target and renamed into place when whole ([`crate::staged`]).
//!
//! [`RunWriter`] is an [`Observer`] of any [`ClosedLoop`], so a run made in
//! user code, with a controller of one's own, gets the same files as
//! `dualarm run` (and `dualarm report` works on it):
//!
//! ```no_run
//! use dualarm_io::run_folder::RunWriter;
//! let scenario = dualarm::Scenario::default();
//! let mut ex = scenario.build().unwrap();
//! let mut writer = RunWriter::create(std::path::Path::new("runs/mine"), &ex, false).unwrap();
//! let start = std::time::Instant::now();
//! let result = ex.run(&mut writer);
//! let pending = writer.finish(&result, start.elapsed().as_secs_f64()).unwrap();
//! let outcome = pending.commit().unwrap(); // runs/mine now holds the whole run
//! println!("{} samples in {}", outcome.summary.steps, outcome.dir.display());
//! ```

mod digest;
pub mod number;
mod summary;
pub mod table;
mod timeseries;
mod verify;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Instant;

use dualarm::closed_loop::ClosedLoop;
use dualarm::record::{Sample, Summary};
use dualarm::sim::{Observer, System};
use dualarm::{Experiment, Scenario, SimError};

pub use digest::{Digest, FileDigest};
/// Whether `scenario` is the paper's experiment: the reference scenario in
/// everything but its name and its controller (the part a comparison varies),
/// compared as run (sim.dt resolved, as a run folder's scenario.toml holds it).
/// Only such a run is compared with the paper's numbers.
pub fn is_paper_scenario(scenario: &Scenario) -> bool {
    let Ok(reference) = crate::scenario::load(None, &[]) else { return false };
    let Ok(reference) = reference.build().map(|ex| ex.scenario) else { return false };
    let mut sc = scenario.clone();
    sc.name.clone_from(&reference.name);
    sc.controller = reference.controller.clone();
    sc == reference
}

pub use summary::{document as summary_document, SummaryInput, PAPER_MAX_ABS_ERROR, PAPER_SOURCE};
pub use timeseries::TimeseriesWriter;
pub use verify::{is_report_file, replaceable_run, verify, REPORT_FILE};

use crate::folder::OutputError;
use crate::staged::Staged;

/// The time series of a run.
pub const TIMESERIES_FILE: &str = "timeseries.csv";
/// The run's figures.
pub const SUMMARY_FILE: &str = summary::SUMMARY_FILE;
/// The resolved scenario.
pub const SCENARIO_FILE: &str = "scenario.toml";

/// Bytes of one `timeseries.csv` row, typically (the reference run: 3001 rows
/// in 3.30 MB); what `dualarm check` multiplies by the samples to state the size.
pub const ROW_BYTES_ESTIMATE: f64 = 1100.0;

/// What one run produced.
#[derive(Debug, Clone)]
pub struct RunOutcome {
    /// The folder holding its files (the partial folder until committed).
    pub dir: PathBuf,
    /// The run's figures over every step it took (`steps` counts the samples, t = 0 … end).
    pub summary: Summary,
    /// Steps planned (`sim.duration / sim.dt`).
    pub planned_steps: usize,
    /// Steps taken (the planned ones when the run reached its end).
    pub steps: usize,
    /// Rows written to `timeseries.csv`.
    pub rows: usize,
    /// Time of the last sample, s (`sim.duration` when the run reached its end).
    pub last_t: f64,
    /// Every k-th step recorded (`sim.record_every`, 1 when omitted).
    pub record_every: usize,
    /// Why and when it stopped early, if it did.
    pub error: Option<SimError>,
    /// Wall-clock time of the simulation and the writing of its rows, s.
    pub wall_time_s: f64,
    /// The run's id, written into `summary.json` with each file's digest.
    pub run_id: String,
}

impl RunOutcome {
    /// "ok", "dropped" (the object left the pads) or "failed" ([`Summary::status`]).
    pub fn status(&self) -> &'static str {
        self.summary.status(self.error.is_some())
    }

    /// Whether the run stopped on a numerical error with the object still held:
    /// the one outcome that is the program's failure, not the physics'.
    pub fn failed(&self) -> bool {
        self.status() == "failed"
    }

    /// Its figures ([`crate::figures`]).
    pub fn figures(&self) -> crate::figures::RunFigures<'_> {
        crate::figures::RunFigures { summary: &self.summary, steps: self.steps }
    }

    /// What its `summary.json` is made of.
    pub fn summary_input<'a>(&'a self, scenario: &'a Scenario, controller: Option<&'a str>, files: &'a BTreeMap<String, FileDigest>) -> SummaryInput<'a> {
        SummaryInput {
            scenario,
            status: self.status(),
            error: self.error.as_ref(),
            controller,
            figures: self.figures(),
            planned_steps: self.planned_steps,
            wall_time_s: self.wall_time_s,
            record_every: self.record_every,
            rows: self.rows,
            files: Some((&self.run_id, files)),
        }
    }
}

/// An observer writing a run folder as the run goes ([module docs](self)).
#[derive(Debug)]
pub struct RunWriter {
    staged: Staged,
    scenario: Scenario,
    controller: Option<String>,
    run_id: String,
    scenario_digest: FileDigest,
    rows: Option<TimeseriesWriter>,
    error: Option<std::io::Error>,
    summary: Summary,
    every: usize,
    seen: usize,
    pending: Option<Sample>,
    last_t: f64,
    planned_steps: usize,
}

impl RunWriter {
    /// Starts the folder `target` for a run of the experiment `ex` and writes
    /// its `scenario.toml` (the scenario as the experiment resolved it, with
    /// the step it takes: `dualarm run`'s file) and the header of
    /// `timeseries.csv`; the summary counts `ex`'s planned steps (control
    /// periods with a control rate) and its drives' saturation. A `target` in
    /// use is refused unless `replace` (then it is replaced whole at
    /// [`PendingRun::commit`]). A loop of one's own around the experiment's
    /// plant (another controller) is written with the experiment it came from.
    pub fn create(target: &Path, ex: &Experiment, replace: bool) -> Result<Self, OutputError> {
        let scenario = &ex.scenario;
        if replace && crate::staged::in_use(target) {
            // --force replaces a run folder dualarm wrote, nothing else
            replaceable_run(target).map_err(|why| OutputError {
                path: target.to_path_buf(),
                source: std::io::Error::other(format!("{why}; --force replaces only a run folder dualarm wrote")),
            })?;
        }
        let staged = Staged::create(target, replace)?;
        let text = crate::reference::to_toml(scenario);
        crate::folder::write_atomic(staged.path(), SCENARIO_FILE, |w| w.write_all(text.as_bytes()))?;
        let csv = staged.path().join(TIMESERIES_FILE);
        let rows = TimeseriesWriter::create(&csv, Some(ex.control_period())).map_err(|source| OutputError { path: csv, source })?;
        Ok(Self {
            staged,
            scenario: scenario.clone(),
            controller: None,
            run_id: crate::folder::new_run_id(),
            scenario_digest: Digest::of(text.as_bytes()),
            rows: Some(rows),
            error: None,
            summary: ex.summary_start(),
            every: ex.record_every,
            seen: 0,
            pending: None,
            last_t: f64::NAN,
            planned_steps: ex.steps,
        })
    }

    /// Names the controller in `summary.json` (a controller of one's own; default: `controller.kind`).
    pub fn with_controller_name(mut self, name: &str) -> Self {
        self.controller = Some(name.to_string());
        self
    }

    /// The partial folder being written.
    pub fn dir(&self) -> &Path {
        self.staged.path()
    }

    /// Takes one sample: into the summary always, into `timeseries.csv` when
    /// it falls on the recording interval (the last sample is written by [`finish`](Self::finish)).
    pub fn record(&mut self, s: &Sample) {
        self.summary.add(s);
        self.last_t = s.0[0];
        let on_grid = self.seen.is_multiple_of(self.every);
        self.seen += 1;
        if on_grid {
            self.pending = None;
            self.write_row(s);
        } else {
            self.pending = Some(*s);
        }
    }

    fn write_row(&mut self, s: &Sample) {
        if self.error.is_some() {
            return;
        }
        if let Some(w) = self.rows.as_mut() {
            if let Err(e) = w.write(s) {
                self.error = Some(e);
            }
        }
    }

    /// Ends the run: writes its last sample (when the interval skipped it),
    /// flushes `timeseries.csv` and writes `summary.json`. `result` is what the
    /// simulation returned, `wall_time_s` how long it took.
    pub fn finish(mut self, result: &Result<(), SimError>, wall_time_s: f64) -> Result<PendingRun, OutputError> {
        if let Some(last) = self.pending.take() {
            self.write_row(&last);
        }
        let csv_path = self.staged.path().join(TIMESERIES_FILE);
        let writer = self.rows.take().expect("finish is called once");
        let rows = writer.rows();
        if let Some(source) = self.error.take() {
            return Err(OutputError { path: csv_path, source });
        }
        let csv_digest = writer.finish().map_err(|source| OutputError { path: csv_path, source })?;
        let summary = std::mem::replace(&mut self.summary, Summary::start()).finish();
        let steps = crate::figures::steps_taken(&summary, self.planned_steps, result.is_err());
        let outcome = RunOutcome {
            dir: self.staged.path().to_path_buf(),
            summary,
            planned_steps: self.planned_steps,
            steps,
            rows,
            last_t: self.last_t,
            record_every: self.every,
            error: result.clone().err(),
            wall_time_s,
            run_id: self.run_id.clone(),
        };
        let files = BTreeMap::from([(SCENARIO_FILE.to_string(), self.scenario_digest.clone()), (TIMESERIES_FILE.to_string(), csv_digest)]);
        summary::write_summary(self.staged.path(), &outcome.summary_input(&self.scenario, self.controller.as_deref(), &files))?;
        Ok(PendingRun { staged: self.staged, outcome })
    }
}

impl<P, C> Observer<ClosedLoop<P, C>> for RunWriter
where
    ClosedLoop<P, C>: System,
    P: dualarm::plant::Plant,
    C: dualarm::control::Controller,
{
    fn observe(&mut self, _t: f64, x: &[f64], system: &ClosedLoop<P, C>) {
        if let Some(o) = system.outputs() {
            let w_hat_norm = system.controller.weight_norm(&x[system.plant_dim()..]);
            self.record(&Sample::from_outputs(o, w_hat_norm));
        }
    }
}

/// A whole run in its partial folder: add files to [`PendingRun::dir`] (figures,
/// a report), then [`PendingRun::commit`] puts the folder in place.
#[derive(Debug)]
pub struct PendingRun {
    staged: Staged,
    outcome: RunOutcome,
}

impl PendingRun {
    /// The partial folder.
    pub fn dir(&self) -> &Path {
        self.staged.path()
    }

    /// Where the folder will be.
    pub fn target(&self) -> &Path {
        self.staged.target()
    }

    /// What the run produced.
    pub fn outcome(&self) -> &RunOutcome {
        &self.outcome
    }

    /// Renames the folder into place (replacing a used target whole when
    /// created with `replace`).
    pub fn commit(self) -> Result<RunOutcome, OutputError> {
        let mut outcome = self.outcome;
        outcome.dir = self.staged.commit()?;
        Ok(outcome)
    }
}

/// Runs a built experiment into the folder `target` (not yet committed).
pub fn run_experiment(mut ex: Experiment, target: &Path, replace: bool) -> Result<PendingRun, OutputError> {
    let mut writer = RunWriter::create(target, &ex, replace)?;
    let start = Instant::now();
    let result = ex.run(&mut writer);
    let wall_time_s = start.elapsed().as_secs_f64();
    writer.finish(&result, wall_time_s)
}
