//! One run: into a folder (rows streamed to disk, the folder built aside and
//! put in place when whole, its report made inside it first), or in memory
//! (every sample kept, for Python's arrays).

use std::path::Path;
use std::time::Instant;

use dualarm::record::{Recorder, Sample, Summary};
use dualarm::{Experiment, SimError};
use dualarm_io::run_folder::{PendingRun, RunOutcome};
use dualarm_report::{ReportFiles, Window};

use crate::StudyError;

/// What to make besides the run's files.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RunOptions {
    /// Replace a used folder whole (it must be one dualarm wrote).
    pub replace: bool,
    /// Make the figures and report.html (with the time plots' window).
    pub report: Option<Option<Window>>,
}

/// A run in its folder, put in place.
#[derive(Debug)]
pub struct RunFolder {
    /// What the run produced (its `dir` the folder in place).
    pub outcome: RunOutcome,
    /// The figures and report.html, when asked for and made.
    pub report: Option<ReportFiles>,
    /// Why a failed run has no report (no row recorded): a warning, not an error.
    pub report_warning: Option<String>,
}

/// Runs `ex` into the folder `dir` and puts it in place. A `dir` that holds
/// files is refused unless `options.replace`. The report, when asked for, is
/// written into the folder before it is put in place; a failed run whose
/// report cannot be made keeps its files and says why.
pub fn run_into(ex: Experiment, dir: &Path, options: RunOptions) -> Result<RunFolder, StudyError> {
    let pending = dualarm_io::run_folder::run_experiment(ex, dir, options.replace)?;
    finish(pending, options.report)
}

/// Makes the report of a pending run (when `report` asks for one) and puts its folder in place.
pub fn finish(pending: PendingRun, report: Option<Option<Window>>) -> Result<RunFolder, StudyError> {
    let mut warning = None;
    let files = match report {
        None => None,
        Some(window) => match dualarm_report::write_run_report(pending.dir(), window) {
            Ok(files) => Some(files),
            Err(e) if pending.outcome().failed() => {
                warning = Some(format!("no figures nor report for the failed run: {e}"));
                None
            }
            Err(e) => return Err(e.into()),
        },
    };
    let outcome = pending.commit()?;
    // the report's files, at the folder's final place
    let files = files.map(|f| relocate(f, &outcome.dir));
    Ok(RunFolder { outcome, report: files, report_warning: warning })
}

/// The report's files moved with their folder to `dir`.
pub fn relocate(files: ReportFiles, dir: &Path) -> ReportFiles {
    let at = |p: &Path| dir.join(p.file_name().unwrap_or_default());
    ReportFiles { figures: files.figures.iter().map(|p| at(p)).collect(), html: at(&files.html) }
}

/// A run kept in memory: every sample, its summary, how it ended.
#[derive(Debug, Clone)]
pub struct RecordedRun {
    /// The experiment's resolved scenario.
    pub scenario: dualarm::Scenario,
    /// Every sample (one per step or control period, and the end).
    pub samples: Vec<Sample>,
    /// Their summary.
    pub summary: Summary,
    /// Steps (or control periods) planned.
    pub planned_steps: usize,
    /// Every k-th step is what a folder would record.
    pub record_every: usize,
    /// Why and when it stopped early.
    pub error: Option<SimError>,
    /// Wall-clock time to simulate, s.
    pub wall_time_s: f64,
}

impl RecordedRun {
    /// "ok", "dropped" or "failed".
    pub fn status(&self) -> &'static str {
        self.summary.status(self.error.is_some())
    }

    /// Steps taken ([`dualarm_io::figures::steps_taken`]).
    pub fn steps(&self) -> usize {
        dualarm_io::figures::steps_taken(&self.summary, self.planned_steps, self.error.is_some())
    }

    /// Its figures.
    pub fn figures(&self) -> dualarm_io::figures::RunFigures<'_> {
        dualarm_io::figures::RunFigures { summary: &self.summary, steps: self.steps() }
    }

    /// The text `summary.json` would hold for this run (without the folder's
    /// rows, id and digests); `controller` names a controller of one's own.
    pub fn summary_document(&self, controller: Option<&str>) -> String {
        dualarm_io::run_folder::summary_document(&dualarm_io::run_folder::SummaryInput {
            scenario: &self.scenario,
            status: self.status(),
            error: self.error.as_ref(),
            controller,
            figures: self.figures(),
            planned_steps: self.planned_steps,
            wall_time_s: self.wall_time_s,
            record_every: self.record_every,
            // the rows its folder would hold: every record_every-th sample and the last
            rows: match self.samples.len() {
                0 => 0,
                n => dualarm::experiment::recorded_samples(n - 1, self.record_every),
            },
            files: None,
        })
    }
}

impl RecordedRun {
    /// A run made elsewhere (a loop closed outside the library, a robot's
    /// log) from its samples: `planned_steps` the steps it planned, `error`
    /// why it stopped early; its summary as a folder's would be.
    pub fn from_samples(scenario: dualarm::Scenario, samples: Vec<Sample>, planned_steps: usize, error: Option<SimError>, wall_time_s: f64) -> Self {
        let summary = Summary::of(&samples);
        let record_every = 1;
        Self { scenario, samples, summary, planned_steps, record_every, error, wall_time_s }
    }
}

/// Runs `ex` to its end (or its numerical failure), every sample in memory.
pub fn run_recorded(ex: Experiment) -> RecordedRun {
    run_recorded_until(ex, &mut || false)
}

/// A recorder that asks `stop` after each step whether to end the run there.
struct Until<'a> {
    rec: Recorder,
    stop: &'a mut dyn FnMut() -> bool,
}

impl dualarm::sim::Observer<dualarm::experiment::Loop> for Until<'_> {
    fn observe(&mut self, t: f64, x: &[f64], system: &dualarm::experiment::Loop) {
        self.rec.observe(t, x, system);
    }
    fn stop(&mut self) -> bool {
        (self.stop)()
    }
}

/// [`run_recorded`], asking `stop` after each step whether to end the run
/// there (a front end's Ctrl-C): it then ends `failed`, its error
/// `interrupted`, with the samples so far.
pub fn run_recorded_until(mut ex: Experiment, stop: &mut dyn FnMut() -> bool) -> RecordedRun {
    let mut until = Until { rec: Recorder::with_capacity(ex.steps + 1), stop };
    let start = Instant::now();
    let result = ex.run(&mut until);
    let rec = until.rec;
    let wall_time_s = start.elapsed().as_secs_f64();
    RecordedRun {
        scenario: ex.scenario.clone(),
        summary: ex.summarise(&rec.samples),
        samples: rec.samples,
        planned_steps: ex.steps,
        record_every: ex.record_every,
        error: result.err(),
        wall_time_s,
    }
}

/// Writes a run kept in memory (or made elsewhere: Python's `Sim`, a robot's
/// log) as the folder `dir`, with the same writer as a run into a folder:
/// the samples a folder records (every `record_every`-th and the last).
pub fn write_recorded(run: &RecordedRun, dir: &Path, controller: Option<&str>, replace: bool) -> Result<RunOutcome, StudyError> {
    let ex = run.scenario.build().map_err(|e| StudyError::invalid(e.to_string()))?;
    let mut w = dualarm_io::run_folder::RunWriter::create(dir, &ex, replace)?;
    if let Some(c) = controller {
        w = w.with_controller_name(c);
    }
    for s in &run.samples {
        w.record(s);
    }
    let result = match &run.error {
        None => Ok(()),
        Some(e) => Err(e.clone()),
    };
    Ok(w.finish(&result, run.wall_time_s)?.commit()?)
}

/// The default folder name of a run: the scenario's name, then `+key=value`
/// for each override (the key's last segment), at most 80 characters
/// (`+N-more` stands for the rest): `paper+kind=eq14`.
pub fn folder_name(scenario: &str, sets: &[String]) -> String {
    let mut name = scenario.to_string();
    for (i, set) in sets.iter().enumerate() {
        let (key, value) = set.split_once('=').unwrap_or((set, ""));
        let key = key.trim();
        let last = key.rsplit('.').next().unwrap_or(key);
        let value: String = value.trim().chars().filter(|c| !"[]{}\"' ".contains(*c)).collect();
        let part = dualarm_io::folder::safe_name(&format!("{last}={value}"));
        if name.len() + 1 + part.len() > 80 {
            name.push_str(&format!("+{}-more", sets.len() - i));
            break;
        }
        name.push('+');
        name.push_str(&part);
    }
    name
}
