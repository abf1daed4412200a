//! `summary.json`: how the run was made and how it ended, its figures (from
//! the one table, [`crate::figures::FIGURES`], at their `json` places), and
//! what ties the folder's files to this run (its id, each file's size and
//! digest). [`document`] is the text every front end gives (the file, and
//! Python's `Run.summary`).

use std::collections::BTreeMap;
use std::path::Path;

use dualarm::Scenario;
use serde::ser::{SerializeMap, SerializeSeq};
use serde::{Serialize, Serializer};
use serde_json::{json, Value};

use super::digest::FileDigest;
use crate::figures::{FigureValue, RunFigures, FIGURES};
use crate::folder::{write_atomic, OutputError};

/// The paper's maximum tracking errors under the 30 % deviation (Figures 4–6): x m, y m, θ rad.
pub const PAPER_MAX_ABS_ERROR: [f64; 3] = [5e-3, 6e-4, 0.015];

/// Where the paper's figures come from, as `summary.json` says it.
pub const PAPER_SOURCE: &str = "the paper's Figures 4-6 (30% model deviation)";

/// The file's name.
pub const SUMMARY_FILE: &str = "summary.json";

/// A finite number, or `null` for NaN and ±∞ (JSON has neither).
fn fin(x: f64) -> Value {
    if x.is_finite() {
        json!(x)
    } else {
        Value::Null
    }
}

/// A JSON object whose keys keep the order they were inserted in (serde_json's
/// `Map` sorts them without its `preserve_order` feature).
#[derive(Debug, Default)]
struct Ordered(Vec<(String, Node)>);

#[derive(Debug)]
enum Node {
    Leaf(Value),
    Object(Ordered),
    Array(Vec<Value>),
}

impl Ordered {
    fn push(&mut self, key: &str, v: Value) {
        self.0.push((key.to_string(), Node::Leaf(v)));
    }

    /// Inserts `v` at the dotted place `path` (`a.b`, `a[i]`), making the
    /// objects and arrays on the way; an absent value is left out.
    fn insert(&mut self, path: &str, v: Option<Value>) {
        let Some(v) = v else { return };
        let (head, rest) = match path.split_once('.') {
            Some((h, r)) => (h, Some(r)),
            None => (path, None),
        };
        if let Some((name, _index)) = head.split_once('[') {
            match self.0.iter_mut().find(|(k, _)| k == name) {
                Some((_, Node::Array(a))) => a.push(v),
                _ => self.0.push((name.to_string(), Node::Array(vec![v]))),
            }
            return;
        }
        match rest {
            None => self.push(head, v),
            Some(rest) => {
                if !matches!(self.0.iter().find(|(k, _)| k == head), Some((_, Node::Object(_)))) {
                    self.0.push((head.to_string(), Node::Object(Ordered::default())));
                }
                if let Some((_, Node::Object(o))) = self.0.iter_mut().find(|(k, _)| k == head) {
                    o.insert(rest, Some(v));
                }
            }
        }
    }
}

impl Serialize for Ordered {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(Some(self.0.len()))?;
        for (k, v) in &self.0 {
            m.serialize_entry(k, v)?;
        }
        m.end()
    }
}

impl Serialize for Node {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            Node::Leaf(v) => v.serialize(s),
            Node::Object(o) => o.serialize(s),
            Node::Array(a) => {
                let mut q = s.serialize_seq(Some(a.len()))?;
                for v in a {
                    q.serialize_element(v)?;
                }
                q.end()
            }
        }
    }
}

/// How a run ended and was made, for its summary.
#[derive(Debug, Clone, Copy)]
pub struct SummaryInput<'a> {
    /// The resolved scenario.
    pub scenario: &'a Scenario,
    /// `"ok"`, `"dropped"` or `"failed"`.
    pub status: &'static str,
    /// Why and when it stopped early.
    pub error: Option<&'a dualarm::SimError>,
    /// The controller's name (default: `controller.kind`).
    pub controller: Option<&'a str>,
    /// Its figures.
    pub figures: RunFigures<'a>,
    /// Steps planned.
    pub planned_steps: usize,
    /// Wall-clock time to simulate and write, s.
    pub wall_time_s: f64,
    /// Every k-th step recorded.
    pub record_every: usize,
    /// Rows of `timeseries.csv` (of a run in memory: the rows its folder would hold).
    pub rows: usize,
    /// The run's id and its files' digests (None, `null`: not written to a folder).
    pub files: Option<(&'a str, &'a BTreeMap<String, FileDigest>)>,
}

/// The text of `summary.json` (pretty JSON, no trailing newline).
pub fn document(i: &SummaryInput) -> String {
    let sc = i.scenario;
    let mut d = Ordered::default();
    d.push("status", json!(i.status));
    d.push("error", i.error.map_or(Value::Null, |e| json!(e.to_string())));
    d.push("failed_at", i.error.map_or(Value::Null, |e| json!(e.t)));
    d.push("scenario", json!(sc.name));
    let mut c = Ordered::default();
    c.push("kind", i.controller.map(|c| json!(c)).unwrap_or_else(|| name(&sc.controller.kind)));
    c.push("variant", name(&sc.controller.variant));
    d.0.push(("controller".into(), Node::Object(c)));
    d.push("plant", name(&sc.plant.kind));
    d.push("planned_steps", json!(i.planned_steps));
    d.push("dt", sc.sim.dt.map_or(Value::Null, |v| json!(v)));
    d.push("wall_time_s", json!(i.wall_time_s));
    for fig in &FIGURES {
        let v = match (fig.value)(&i.figures) {
            FigureValue::Number(x) => Some(fin(x)),
            FigureValue::Count(n) => Some(json!(n)),
            FigureValue::Absent => None,
        };
        d.insert(fig.json, v);
    }
    let mut paper = Ordered::default();
    paper.insert("max_abs_error.x", Some(fin(PAPER_MAX_ABS_ERROR[0])));
    paper.insert("max_abs_error.y", Some(fin(PAPER_MAX_ABS_ERROR[1])));
    paper.insert("max_abs_error.theta", Some(fin(PAPER_MAX_ABS_ERROR[2])));
    paper.push("source", json!(PAPER_SOURCE));
    d.0.push(("paper".into(), Node::Object(paper)));
    d.push("samples", json!(i.figures.summary.steps));
    d.push("record_every", json!(i.record_every));
    d.push("rows", json!(i.rows));
    match i.files {
        Some((run_id, files)) => {
            d.push("run_id", json!(run_id));
            d.push("files", serde_json::to_value(files).unwrap_or(Value::Null));
        }
        None => {
            d.push("run_id", Value::Null);
            d.push("files", Value::Null);
        }
    }
    serde_json::to_string_pretty(&d).unwrap_or_default()
}

/// Writes `summary.json` into `dir`.
pub fn write_summary(dir: &Path, input: &SummaryInput) -> Result<(), OutputError> {
    let text = document(input);
    write_atomic(dir, SUMMARY_FILE, |w| writeln!(w, "{text}")).map(drop)
}

/// A scenario enum as written in a scenario file ("paper", "rigid").
fn name<T: Serialize>(v: &T) -> Value {
    serde_json::to_value(v).unwrap_or(Value::Null)
}
