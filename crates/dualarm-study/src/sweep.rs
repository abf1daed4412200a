//! A sweep: hundreds of runs of one scenario over a grid of values and
//! random draws ([`dualarm_io::grid::Plan`]), in parallel and in memory (no
//! run folder: each run's figures go to one row), into a sweep folder
//! ([`dualarm_io::sweep_folder`]): resumable after a kill (the journal),
//! reproducible whatever the worker threads, and splittable into `--shard K/N`
//! slices that [`merge`] joins into the same `results.csv`. Every row is
//! prepared as a single run is ([`crate::prepare`]): a sweep refuses what a
//! run refuses, as a `failed` row naming why.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use dualarm_io::grid::{combination, Plan, Random, Shard, Vary};
use dualarm_io::staged::Lock;
use dualarm_io::sweep_folder::{self, Journal, Manifest};
use dualarm_report::ReportFiles;
use rayon::prelude::*;

use crate::source::ScenarioSource;
use crate::StudyError;

/// The reason of a sweep stopped by its progress callback (the error's message).
pub const INTERRUPTED: &str = "interrupted: the finished runs are in the journal; run the sweep again to continue";

/// What a sweep runs, as its arguments give it.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepSpec {
    /// The scenario and its overrides.
    pub source: ScenarioSource,
    /// `KEY=V1,V2,...` grid keys (every combination runs).
    pub grid: Vec<String>,
    /// `KEY=uniform(A,B)` keys drawn for each run.
    pub random: Vec<String>,
    /// Random draws per grid combination (≥ 1).
    pub samples: usize,
    /// Seed of the draws: run i's values depend only on (seed, i).
    pub seed: u64,
    /// `K/N`: only the runs whose index is K − 1 modulo N.
    pub shard: Option<String>,
}

/// Grids of more combinations than this are checked value by value before a
/// sweep starts (a combination invalid only with another is a failed row);
/// smaller grids are checked combination by combination.
const CHECK_EVERY_COMBINATION: usize = 10_000;

/// A sweep's arguments, checked: nothing is written yet.
#[derive(Debug, Clone)]
pub struct PreparedSweep {
    /// Every run, by index.
    pub plan: Plan,
    /// The varied keys, in results.csv order.
    pub keys: Vec<String>,
    /// The slice of runs, if any.
    pub shard: Option<Shard>,
    /// The scenario and its overrides.
    pub source: ScenarioSource,
    /// The scenario before the sweep's settings.
    pub base: dualarm::Scenario,
    /// What `sweep.json` holds.
    pub manifest: Manifest,
}

/// Checks a sweep's arguments: at least one key swept, each parsed, no key
/// twice, every grid value and the random ranges' lower ends a valid scenario.
pub fn prepare_sweep(spec: &SweepSpec) -> Result<PreparedSweep, StudyError> {
    if spec.samples == 0 {
        return Err(StudyError::invalid("--samples 0: expected at least 1 draw per grid combination"));
    }
    if spec.grid.is_empty() && spec.random.is_empty() {
        return Err(StudyError::invalid("nothing to sweep: give at least one --grid KEY=V1,V2,... or --random KEY=uniform(A,B)"));
    }
    let grid = spec.grid.iter().map(|g| Vary::parse(g)).collect::<Result<Vec<_>, _>>()?;
    let random = spec.random.iter().map(|r| Random::parse(r)).collect::<Result<Vec<_>, _>>()?;
    let shard = spec.shard.as_deref().map(Shard::parse).transpose()?;
    let plan = Plan::new(grid, random, spec.samples, spec.seed)?;
    let keys = plan.keys();
    dualarm_io::grid::refuse_repeated_keys(&keys, "--grid/--random")?;
    let base = spec.source.scenario()?;
    let lows: Vec<String> = plan.random.iter().map(|r| format!("{}={:?}", r.key, r.low)).collect();
    let trials: Vec<Vec<(String, String)>> = if plan.combination_count() <= CHECK_EVERY_COMBINATION {
        (0..plan.combination_count()).map(|c| combination(&plan.grid, c)).collect()
    } else {
        plan.grid.iter().flat_map(|v| v.values.iter().map(|x| vec![(v.key.clone(), x.clone())])).collect()
    };
    for combo in trials {
        let sets: Vec<String> = combo.iter().map(|(k, v)| format!("{k}={v}")).chain(lows.iter().cloned()).collect();
        spec.source.resolve(&sets)?;
    }
    let manifest = Manifest {
        version: sweep_folder::FORMAT_VERSION,
        scenario_text: spec.source.text.clone(),
        scenario_path: spec.source.path.as_ref().map(|p| p.display().to_string()),
        sets: spec.source.sets.clone(),
        grid: spec.grid.clone(),
        random: spec.random.clone(),
        samples: spec.samples,
        seed: spec.seed,
        shard,
        runs: plan.len(),
    };
    Ok(PreparedSweep { plan, keys, shard, source: spec.source.clone(), base, manifest })
}

/// A sweep folder taken for this sweep: its lock held, its manifest matched,
/// its journal read. [`OpenSweep::run`] runs what is left.
#[derive(Debug)]
pub struct OpenSweep {
    prepared: PreparedSweep,
    /// The folder.
    pub dir: PathBuf,
    _lock: Lock,
    done: BTreeMap<usize, String>,
    /// Runs this sweep (or its shard) owns.
    pub total: usize,
    /// Of them, done before (a resumed sweep).
    pub already_done: usize,
    /// Worker threads it will use.
    pub threads: usize,
}

/// Opens (or continues) the sweep in `dir` (created if needed): refused when
/// `dir` holds a different sweep. `jobs` is the worker threads asked for
/// (default every core), clamped to the cores this process may use and to the
/// runs left: the results are the same whatever the count.
pub fn open_sweep(prepared: PreparedSweep, dir: &Path, jobs: Option<usize>) -> Result<OpenSweep, StudyError> {
    if jobs == Some(0) {
        return Err(StudyError::invalid("--jobs 0: expected at least 1 worker thread"));
    }
    dualarm_io::folder::ensure_dir(dir)?;
    refuse_foreign_folder(dir)?;
    // one sweep at a time in a folder: a second one started into it is refused
    let lock = Lock::acquire(dir)?;
    match sweep_folder::read_manifest(dir).map_err(StudyError::invalid)? {
        Some(m) if m == prepared.manifest => {}
        Some(m) => {
            return Err(StudyError::invalid(format!(
                "{} holds a different sweep ({}); use another --out folder, or the arguments it was started with",
                dir.display(),
                sweep_folder::manifest_difference(&m, &prepared.manifest)
            )))
        }
        None => sweep_folder::write_manifest(dir, &prepared.manifest)?,
    }
    let done = sweep_folder::read_journal(dir)?;
    let shard = prepared.shard;
    let runs = prepared.plan.len();
    let owned = |i: &usize| shard.is_none_or(|s| s.owns(*i));
    let total = owned_count(runs, shard);
    let already_done = done.keys().filter(|i| **i < runs && owned(i)).count();
    let threads = worker_threads(jobs, total - already_done);
    Ok(OpenSweep { prepared, dir: dir.to_path_buf(), _lock: lock, done, total, already_done, threads })
}

/// A finished sweep.
#[derive(Debug)]
pub struct SweepOutcome {
    /// The folder.
    pub dir: PathBuf,
    /// `results.csv`.
    pub results: PathBuf,
    /// Rows in it.
    pub rows: usize,
    /// Rows whose status is not `ok`.
    pub failed: usize,
    /// Its report, when asked for.
    pub report: Option<ReportFiles>,
}

impl OpenSweep {
    /// Runs every run left, each finished run's row journalled as it ends
    /// (`progress(done, total)` after each: false stops the sweep there, its
    /// finished rows kept in the journal, resumable), then writes
    /// `results.csv` and, when `report`, the figures and report.html.
    pub fn run(self, report: bool, progress: &(dyn Fn(usize, usize) -> bool + Sync)) -> Result<SweepOutcome, StudyError> {
        let p = &self.prepared;
        let shard = p.shard;
        let owned = |i: &usize| shard.is_none_or(|s| s.owns(*i));
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(self.threads)
            .build()
            .map_err(|e| StudyError::invalid(format!("cannot start the worker threads: {e}")))?;
        let journal = Mutex::new(Journal::open(&self.dir)?);
        let count = Mutex::new(self.already_done);
        let result: Result<(), dualarm_io::folder::OutputError> = pool.install(|| {
            (0..p.plan.len()).into_par_iter().filter(|i| owned(i) && !self.done.contains_key(i)).try_for_each(|i| {
                let row = run_row(&p.source, i, &p.plan.settings(i));
                let r = journal.lock().unwrap_or_else(|e| e.into_inner()).append(&row);
                let mut n = count.lock().unwrap_or_else(|e| e.into_inner());
                *n += 1;
                if !progress(*n, self.total) {
                    return Err(dualarm_io::folder::OutputError { path: self.dir.clone(), source: std::io::Error::other(INTERRUPTED) });
                }
                r
            })
        });
        result?;
        finish(&self.dir, &p.keys, report)
    }
}

/// One run of a sweep, in memory: its results.csv row. A run that cannot be
/// prepared (a range, an unreachable path) is a `failed` row naming why.
pub fn run_row(source: &ScenarioSource, index: usize, settings: &[(String, String)]) -> String {
    let values: Vec<String> = settings.iter().map(|(_, v)| v.clone()).collect();
    let sets: Vec<String> = settings.iter().map(|(k, v)| format!("{k}={v}")).collect();
    let prepared = source.resolve(&sets).and_then(|s| crate::prepare(&s));
    match prepared {
        Err(e) => sweep_folder::results_row(index, &values, "failed", &dualarm_io::figures::unbuilt_csv(), &format!("invalid: {e}")),
        Ok(p) => {
            let mut ex = p.experiment;
            // the figures sample by sample: memory does not grow with the run
            let mut s = ex.summary_start();
            let result = ex.run(&mut s);
            let s = s.finish();
            let stopped = result.is_err();
            let status = s.status(stopped);
            let reason = match (&result, s.dropped_at) {
                (_, Some(t)) => format!("object dropped at t = {t} s"),
                (Err(e), None) => e.to_string(),
                (Ok(()), None) => String::new(),
            };
            let steps = dualarm_io::figures::steps_taken(&s, ex.steps, stopped);
            let figures = dualarm_io::figures::RunFigures { summary: &s, steps };
            let fields: Vec<String> = dualarm_io::figures::values(&figures).iter().map(|v| v.csv()).collect();
            sweep_folder::results_row(index, &values, status, &fields, &reason)
        }
    }
}

/// A sweep writes only into an empty folder or its own sweep's (one holding
/// `sweep.json`): never over files it did not write.
fn refuse_foreign_folder(dir: &Path) -> Result<(), StudyError> {
    // the lock file is the sweep's own (a held one is refused by the lock itself, a stale one is free)
    let foreign = std::fs::read_dir(dir).map(|entries| entries.flatten().any(|e| e.file_name() != ".lock")).unwrap_or(false);
    if foreign && !dir.join(sweep_folder::MANIFEST).is_file() {
        return Err(StudyError::invalid(format!(
            "{} holds files but no {}: it is not a sweep folder, and a sweep never writes over files it did not write; choose an empty or new folder",
            dir.display(),
            sweep_folder::MANIFEST
        )));
    }
    Ok(())
}

/// How many of `runs` run indices `shard` owns (all without a shard).
fn owned_count(runs: usize, shard: Option<Shard>) -> usize {
    match shard {
        None => runs,
        Some(s) => {
            let (k, n) = (s.k as usize - 1, s.n as usize);
            if runs > k {
                (runs - k).div_ceil(n)
            } else {
                0
            }
        }
    }
}

/// The worker threads of a sweep: `jobs` (default: every core), clamped to
/// the cores this process may use and to the runs left to do. Runs are
/// CPU-bound and `results.csv` is the same whatever the count, so threads
/// beyond either bound only cost memory and start-up time; clamping rather
/// than refusing keeps a script written for a larger machine working.
fn worker_threads(jobs: Option<usize>, runs_left: usize) -> usize {
    let cores = std::thread::available_parallelism().map(usize::from).unwrap_or(1);
    jobs.unwrap_or(cores).min(cores).min(runs_left).max(1)
}

/// Rebuilds results.csv from the journal and, when `report`, the sweep's report.
fn finish(dir: &Path, keys: &[String], report: bool) -> Result<SweepOutcome, StudyError> {
    let rows = sweep_folder::read_journal(dir)?;
    let results = sweep_folder::write_results(dir, &sweep_folder::results_header(keys), &rows)?;
    let failed = sweep_folder::count_failed(&rows, keys.len());
    let report = if report { Some(dualarm_report::sweep::write_sweep_report(dir)?) } else { None };
    Ok(SweepOutcome { dir: dir.to_path_buf(), results, rows: rows.len(), failed, report })
}

/// What [`merge`] joined.
#[derive(Debug)]
pub struct MergeOutcome {
    /// Shards joined.
    pub shards: usize,
    /// The merged sweep.
    pub sweep: SweepOutcome,
}

/// Joins the finished shard folders `dirs` of one sweep into `out` (never
/// one of them): the same results.csv a single process gives.
pub fn merge(dirs: &[PathBuf], out: &Path, report: bool) -> Result<MergeOutcome, StudyError> {
    let invalid = |m: String| StudyError::invalid(m);
    let mut first: Option<Manifest> = None;
    let mut shards: BTreeMap<u64, PathBuf> = BTreeMap::new();
    let mut rows = BTreeMap::new();
    let mut count: Option<u64> = None;
    for dir in dirs {
        let m = sweep_folder::read_manifest(dir)
            .map_err(invalid)?
            .ok_or_else(|| invalid(format!("{} is not a sweep folder (no {})", dir.display(), sweep_folder::MANIFEST)))?;
        let Some(shard) = m.shard else { return Err(invalid(format!("{} is a whole sweep, not a --shard K/N slice", dir.display()))) };
        match count {
            None => count = Some(shard.n),
            Some(n) if n != shard.n => return Err(invalid(format!("{} is a slice of {} shards, the others of {n}", dir.display(), shard.n))),
            Some(_) => {}
        }
        let whole = Manifest { shard: None, ..m.clone() };
        match &first {
            None => first = Some(whole),
            Some(f) if *f == whole => {}
            Some(f) => {
                return Err(invalid(format!(
                    "{} is a shard of a different sweep than {} ({})",
                    dir.display(),
                    dirs[0].display(),
                    sweep_folder::manifest_difference(f, &whole)
                )))
            }
        }
        if let Some(other) = shards.insert(shard.k, dir.clone()) {
            return Err(invalid(format!("{} and {} are both shard {}/{}", other.display(), dir.display(), shard.k, shard.n)));
        }
        let done = sweep_folder::read_journal_only(dir)?;
        let want = (0..m.runs).filter(|&i| shard.owns(i)).count();
        if done.len() != want {
            return Err(invalid(format!(
                "{} (shard {}/{}) is unfinished: {} of {want} runs; run its sweep again to complete it",
                dir.display(),
                shard.k,
                shard.n,
                done.len()
            )));
        }
        rows.extend(done);
    }
    let m = first.ok_or_else(|| invalid("no folders to merge".into()))?;
    let n = count.ok_or_else(|| invalid("no shard folders".into()))?;
    let missing: Vec<String> = (1..=n).filter(|k| !shards.contains_key(k)).map(|k| format!("{k}/{n}")).collect();
    if !missing.is_empty() {
        return Err(invalid(format!("missing shards {}", missing.join(", "))));
    }
    refuse_input_as_output(dirs, out)?;
    dualarm_io::folder::ensure_dir(out)?;
    refuse_foreign_folder(out)?;
    if let Some(there) = sweep_folder::read_manifest(out).map_err(invalid)? {
        if there != m {
            return Err(invalid(format!(
                "--out {} holds another sweep ({}); merge into a new folder",
                out.display(),
                sweep_folder::manifest_difference(&there, &m)
            )));
        }
    }
    let _lock = Lock::acquire(out)?;
    sweep_folder::write_manifest(out, &m)?;
    let keys = keys_of(&m)?;
    let results = sweep_folder::write_results(out, &sweep_folder::results_header(&keys), &rows)?;
    let failed = sweep_folder::count_failed(&rows, keys.len());
    let report = if report { Some(dualarm_report::sweep::write_sweep_report(out)?) } else { None };
    Ok(MergeOutcome { shards: shards.len(), sweep: SweepOutcome { dir: out.to_path_buf(), results, rows: rows.len(), failed, report } })
}

/// Merge reads its inputs and never writes them: `out` must be none of them.
fn refuse_input_as_output(dirs: &[PathBuf], out: &Path) -> Result<(), StudyError> {
    let canon = |p: &Path| std::fs::canonicalize(p).unwrap_or_else(|_| p.to_path_buf());
    let out_c = canon(out);
    match dirs.iter().find(|d| canon(d) == out_c) {
        Some(d) => Err(StudyError::invalid(format!(
            "--out {} is one of the inputs ({}): merge never writes into its inputs; choose a new folder",
            out.display(),
            d.display()
        ))),
        None => Ok(()),
    }
}

/// The plan a manifest records.
fn plan_of(m: &Manifest) -> Result<Plan, StudyError> {
    let grid = m.grid.iter().map(|g| Vary::parse(g)).collect::<Result<Vec<_>, _>>()?;
    let random = m.random.iter().map(|r| Random::parse(r)).collect::<Result<Vec<_>, _>>()?;
    if m.samples == 0 {
        return Err(StudyError::invalid(format!("{}: samples = 0: expected at least 1 draw per grid combination", sweep_folder::MANIFEST)));
    }
    let plan = Plan::new(grid, random, m.samples, m.seed)?;
    if plan.len() != m.runs {
        return Err(StudyError::invalid(format!(
            "{}: runs = {}, but its grid and samples give {} runs: the file was edited",
            sweep_folder::MANIFEST,
            m.runs,
            plan.len()
        )));
    }
    Ok(plan)
}

/// The varied keys of a manifest's sweep, in results.csv order.
fn keys_of(m: &Manifest) -> Result<Vec<String>, StudyError> {
    Ok(plan_of(m)?.keys())
}

/// The scenario of run `id` of the sweep in `dir` (to run it alone: `--rerun ID`).
pub fn rerun_scenario(dir: &Path, id: usize) -> Result<dualarm::Scenario, StudyError> {
    let m = sweep_folder::read_manifest(dir)
        .map_err(StudyError::invalid)?
        .ok_or_else(|| StudyError::invalid(format!("{} is not a sweep folder (no {})", dir.display(), sweep_folder::MANIFEST)))?;
    let plan = plan_of(&m)?;
    if id >= plan.len() {
        return Err(StudyError::invalid(format!("--rerun {id}: the sweep in {} has runs 0 to {}", dir.display(), plan.len().saturating_sub(1))));
    }
    let source = ScenarioSource { path: m.scenario_path.as_ref().map(PathBuf::from), text: m.scenario_text.clone(), sets: m.sets.clone() };
    let sets: Vec<String> = plan.settings(id).into_iter().map(|(k, v)| format!("{k}={v}")).collect();
    Ok(source.resolve(&sets)?)
}
