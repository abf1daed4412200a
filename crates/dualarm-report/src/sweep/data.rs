//! A finished sweep folder read back for its report: `sweep.json` (which
//! keys were a grid, which were drawn at random) and `results.csv` (one row
//! per run, columns by header name, read with the `csv` crate).

use std::path::{Path, PathBuf};

use dualarm_io::grid::{combination, combination_count, Random, Vary};
pub use dualarm_io::sweep_folder::is_sweep_folder;
use dualarm_io::sweep_folder::{read_manifest, Manifest, MANIFEST, RESULTS};

use crate::ReportError;

/// The figures' names, the columns of results.csv after the status.
fn figure_names() -> impl Iterator<Item = &'static str> {
    dualarm_io::figures::FIGURES.iter().map(|f| f.name)
}

/// One row of results.csv.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepRow {
    /// The run index.
    pub run: usize,
    /// The varied keys' values, in the order of [`SweepData::keys`].
    pub values: Vec<String>,
    /// `ok`, `dropped` or `failed`.
    pub status: String,
    /// The figures, in the order of [`dualarm_io::figures::FIGURES`] (NaN where undefined).
    pub metrics: Vec<f64>,
    /// Why a run failed, or when it dropped the object.
    pub error: String,
}

/// One combination of the grid keys' values, and its runs.
#[derive(Debug, Clone, PartialEq)]
pub struct Cell {
    /// "controller.kind=eq14", or "all runs" without a grid.
    pub label: String,
    /// The grid values.
    pub values: Vec<String>,
    /// Indices into [`SweepData::rows`].
    pub rows: Vec<usize>,
}

/// A sweep folder, read.
#[derive(Debug, Clone)]
pub struct SweepData {
    /// The folder.
    pub dir: PathBuf,
    /// The arguments of the sweep.
    pub manifest: Manifest,
    /// The grid keys and their values.
    pub grid: Vec<Vary>,
    /// The random keys and their ranges.
    pub random: Vec<Random>,
    /// Every varied key, grid first (the columns after `run`).
    pub keys: Vec<String>,
    /// The rows, in run order.
    pub rows: Vec<SweepRow>,
}

impl SweepData {
    /// Reads `dir/sweep.json` and `dir/results.csv`.
    pub fn load(dir: &Path) -> Result<Self, ReportError> {
        let manifest =
            read_manifest(dir).map_err(|m| ReportError::format(&dir.join(MANIFEST), m))?.ok_or(ReportError::NotARunFolder { path: dir.to_path_buf() })?;
        let bad = |m: String| ReportError::format(&dir.join(MANIFEST), m);
        let grid = manifest.grid.iter().map(|g| Vary::parse(g).map_err(|e| bad(e.to_string()))).collect::<Result<Vec<_>, _>>()?;
        let random = manifest.random.iter().map(|r| Random::parse(r).map_err(|e| bad(e.to_string()))).collect::<Result<Vec<_>, _>>()?;
        let keys: Vec<String> = grid.iter().map(|v| v.key.clone()).chain(random.iter().map(|r| r.key.clone())).collect();
        let path = dir.join(RESULTS);
        let file = dualarm_io::read::open_regular(&path, dualarm_io::read::MAX_RESULTS_BYTES).map_err(|e| ReportError::format(&e.path, e.message))?;
        let mut reader = csv::Reader::from_reader(file);
        let header = reader.headers().map_err(|e| ReportError::format(&path, e.to_string()))?.clone();
        // the header a sweep of this manifest writes, whole: a cut or edited one is refused
        let expected = dualarm_io::sweep_folder::parse_line(&dualarm_io::sweep_folder::results_header(&keys)).unwrap_or_default();
        if header != expected {
            return Err(ReportError::format(
                &path,
                format!(
                    "its header is not the one the sweep of {MANIFEST} writes ({} fields, expected {}: run, the varied keys, status, the figures, error)",
                    header.len(),
                    expected.len()
                ),
            ));
        }
        let col = |name: &str| header.iter().position(|h| h == name).ok_or_else(|| ReportError::format(&path, format!("missing column `{name}`")));
        let run_c = col("run")?;
        let key_c = keys.iter().map(|k| col(k)).collect::<Result<Vec<_>, _>>()?;
        let status_c = col("status")?;
        let metric_c = figure_names().map(col).collect::<Result<Vec<_>, _>>()?;
        let error_c = col("error")?;
        let mut rows = Vec::new();
        let mut seen = std::collections::BTreeSet::new();
        for (line, rec) in reader.records().enumerate() {
            let rec = rec.map_err(|e| ReportError::format(&path, e.to_string()))?;
            let field = |k: usize| rec.get(k).unwrap_or("").to_string();
            let run: usize =
                field(run_c).parse().map_err(|_| ReportError::format(&path, format!("line {}: run `{}` is not a run index", line + 2, field(run_c))))?;
            if run >= manifest.runs || !seen.insert(run) {
                let why = if run >= manifest.runs { format!("beyond the {} runs of {MANIFEST}", manifest.runs) } else { "given twice".into() };
                return Err(ReportError::format(&path, format!("line {}: run {run} is {why}", line + 2)));
            }
            let metrics = metric_c.iter().map(|&k| field(k).parse::<f64>().unwrap_or(f64::NAN)).collect();
            rows.push(SweepRow { run, values: key_c.iter().map(|&k| field(k)).collect(), status: field(status_c), metrics, error: field(error_c) });
        }
        Ok(Self { dir: dir.to_path_buf(), manifest, grid, random, keys, rows })
    }

    /// The grid cells in grid order (the first key varying slowest), each with its rows.
    pub fn cells(&self) -> Vec<Cell> {
        if self.grid.is_empty() {
            return vec![Cell { label: "all runs".into(), values: Vec::new(), rows: (0..self.rows.len()).collect() }];
        }
        let n = self.grid.len();
        let count = combination_count(&self.grid).unwrap_or(0);
        (0..count)
            .map(|i| combination(&self.grid, i))
            .map(|combo| {
                let values: Vec<String> = combo.iter().map(|(_, v)| v.clone()).collect();
                let rows = self.rows.iter().enumerate().filter(|(_, r)| r.values[..n] == values[..]).map(|(i, _)| i).collect();
                Cell { label: combo.iter().map(|(k, v)| format!("{k}={v}")).collect::<Vec<_>>().join(", "), values, rows }
            })
            .collect()
    }

    /// The index of figure `name` in a row's metrics ([`dualarm_io::figures::FIGURES`]).
    pub fn metric_index(name: &str) -> Option<usize> {
        figure_names().position(|f| f == name)
    }
}
