//! A run folder read back: the columns of `timeseries.csv` by header name,
//! `summary.json` as loose JSON, and the resolved `scenario.toml`.

use std::collections::HashMap;
use std::path::Path;

use dualarm::Scenario;

pub use dualarm_io::run_folder::{SCENARIO_FILE, SUMMARY_FILE, TIMESERIES_FILE};

use crate::ReportError;

/// The columns every report needs (the others are drawn when present).
pub const REQUIRED: [&str; 31] = [
    "t", "x", "y", "theta", "x_d", "y_d", "theta_d", "f1", "lambda1", "mu1", "f2", "lambda2", "mu2", "tau1", "tau2", "tau3", "tau4", "tau5", "tau6", "q1",
    "q2", "q3", "q4", "q5", "q6", "e_x", "e_y", "e_theta", "fz_x", "fz_y", "fz_m",
];

/// One run folder, read.
#[derive(Debug, Clone)]
pub struct RunData {
    columns: HashMap<String, Vec<f64>>,
    /// `summary.json` (Null when the file is absent).
    pub summary: serde_json::Value,
    /// `scenario.toml`.
    pub scenario: Scenario,
}

impl RunData {
    /// Reads `dir/timeseries.csv`, `dir/summary.json` (optional) and `dir/scenario.toml`.
    pub fn load(dir: &Path) -> Result<Self, ReportError> {
        // the files must be those of one run (summary.json lists their digests)
        dualarm_io::run_folder::verify(dir).map_err(|e| ReportError::format(dir, e))?;
        let csv_path = dir.join(TIMESERIES_FILE);
        let columns = read_columns(&csv_path)?;
        for name in REQUIRED {
            if !columns.contains_key(name) {
                return Err(ReportError::format(&csv_path, format!("missing column `{name}` (the header must name the columns of dualarm::record::COLUMNS)")));
            }
        }
        if columns["t"].is_empty() {
            return Err(ReportError::format(&csv_path, "no rows after the header: the run recorded no step"));
        }
        let summary_path = dir.join(SUMMARY_FILE);
        let summary = match dualarm_io::read::read_text_if_present(&summary_path, dualarm_io::read::MAX_JSON_BYTES) {
            Ok(Some(text)) => serde_json::from_str(&text).map_err(|e| ReportError::format(&summary_path, format!("not JSON: {e}")))?,
            Ok(None) => serde_json::Value::Null,
            Err(e) => return Err(ReportError::format(&e.path, e.message)),
        };
        let scenario_path = dir.join(SCENARIO_FILE);
        let text = dualarm_io::read::read_text(&scenario_path, dualarm_io::scenario::MAX_FILE_BYTES).map_err(|e| ReportError::format(&e.path, e.message))?;
        let scenario: Scenario = toml::from_str(&text).map_err(|e| ReportError::format(&scenario_path, format!("not a scenario: {e}")))?;
        if scenario.arms.left.links.is_empty() || scenario.arms.right.links.is_empty() {
            return Err(ReportError::format(&scenario_path, "arms.left.links and arms.right.links must each hold at least one link"));
        }
        Ok(Self { columns, summary, scenario })
    }

    /// The rows with t0 ≤ t ≤ t1 (the same summary and scenario).
    pub fn window(&self, t0: f64, t1: f64) -> Self {
        let keep: Vec<bool> = self.t().iter().map(|t| (t0..=t1).contains(t)).collect();
        let columns = self.columns.iter().map(|(k, v)| (k.clone(), v.iter().zip(&keep).filter(|(_, k)| **k).map(|(x, _)| *x).collect())).collect();
        Self { columns, summary: self.summary.clone(), scenario: self.scenario.clone() }
    }

    /// Number of rows.
    pub fn len(&self) -> usize {
        self.columns["t"].len()
    }

    /// Whether it has no row (never for a loaded run: loading refuses one).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Column `name` (a required column, or one present in the file).
    pub fn col(&self, name: &str) -> &[f64] {
        self.columns.get(name).map(Vec::as_slice).unwrap_or(&[])
    }

    /// Column `name` when the file has it.
    pub fn opt(&self, name: &str) -> Option<&[f64]> {
        self.columns.get(name).map(Vec::as_slice)
    }

    /// The time column, s.
    pub fn t(&self) -> &[f64] {
        self.col("t")
    }

    /// max |column| over the finite values (NaN when there is none).
    pub fn max_abs(&self, name: &str) -> f64 {
        self.col(name).iter().filter(|v| v.is_finite()).fold(f64::NAN, |m, v| m.max(v.abs()))
    }

    /// A string field of `summary.json` (`status`, `error`).
    pub fn summary_str(&self, key: &str) -> Option<String> {
        match self.summary.get(key)? {
            serde_json::Value::String(s) => Some(s.clone()),
            serde_json::Value::Null => None,
            other => Some(other.to_string()),
        }
    }

    /// A number of `summary.json` (`wall_time_s`).
    pub fn summary_f64(&self, key: &str) -> Option<f64> {
        self.summary.get(key)?.as_f64()
    }
}

/// Columns by name.
type Columns = HashMap<String, Vec<f64>>;

/// Reads a CSV of numbers with a header: each column by name.
fn read_columns(path: &Path) -> Result<Columns, ReportError> {
    let file = dualarm_io::read::open_regular(path, dualarm_io::read::MAX_TIMESERIES_BYTES).map_err(|e| ReportError::format(&e.path, e.message))?;
    let mut reader = csv::ReaderBuilder::new().has_headers(true).from_reader(file);
    let names: Vec<String> = reader.headers().map_err(|e| csv_error(path, e))?.iter().map(|s| s.trim().to_string()).collect();
    let mut seen = HashMap::new();
    for (k, n) in names.iter().enumerate() {
        if let Some(first) = seen.insert(n.clone(), k) {
            return Err(ReportError::format(path, format!("column `{n}` appears twice in the header (fields {} and {})", first + 1, k + 1)));
        }
    }
    let mut data: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
    let mut record = csv::StringRecord::new();
    let mut line = 1;
    while reader.read_record(&mut record).map_err(|e| csv_error(path, e))? {
        line += 1;
        for (k, field) in record.iter().enumerate() {
            let v: f64 = field.trim().parse().map_err(|_| {
                ReportError::format(path, format!("line {line}, column `{}`: `{field}` is not a number (expected f64, inf, -inf or NaN)", names[k]))
            })?;
            data[k].push(v);
        }
    }
    Ok(names.into_iter().zip(data).collect())
}

fn csv_error(path: &Path, e: csv::Error) -> ReportError {
    let message = e.to_string();
    match e.into_kind() {
        csv::ErrorKind::Io(io) => ReportError::io(path, io),
        _ => ReportError::format(path, message),
    }
}

/// When the object was dropped: `summary.json`'s `dropped_at`, else the first sample with `held` = 0.
pub fn drop_time(run: &RunData) -> Option<f64> {
    if let Some(t) = run.summary_f64("dropped_at") {
        return Some(t);
    }
    let k = run.opt("held")?.iter().position(|&h| h == 0.0)?;
    Some(run.t()[k])
}
