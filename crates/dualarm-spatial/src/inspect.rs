//! What `dualarm robot URDF` shows: a URDF's chain checked as a user checks
//! a model before using it — joints, limits, masses, the tip frame, and at a
//! configuration `q` the tip placement, the mass matrix and the gravity
//! torques. The report is plain data; [`Report::text`] and [`Report::json`]
//! are its two renderings.

use std::fmt::Write;
use std::path::Path;

use serde::Serialize;

use crate::chain::UrdfOptions;
use crate::data::Data;
use crate::kinematics::{forward_kinematics, frame_placement};
use crate::model::Model;
use crate::urdf::UrdfError;

/// Why a report cannot be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum InspectError {
    /// The URDF cannot be read or cut.
    #[error(transparent)]
    Urdf(#[from] UrdfError),
    /// `q` has the wrong length.
    #[error("q has {given} values; the chain {base} -> {tip} has {expected} joints ({joints})")]
    QLength {
        /// Values given.
        given: usize,
        /// Joints in the chain.
        expected: usize,
        /// The base link.
        base: String,
        /// The tip link.
        tip: String,
        /// The joints' names, comma-separated.
        joints: String,
    },
    /// A value of `q` is not a finite number.
    #[error("q[{index}] = \"{value}\": expected a finite number (rad or m), the values separated by commas")]
    QValue {
        /// Its index.
        index: usize,
        /// Its text.
        value: String,
    },
}

/// One joint of the chain.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct JointReport {
    /// Its name.
    pub name: String,
    /// `revolute`, `continuous` or `prismatic`.
    #[serde(rename = "type")]
    pub kind: String,
    /// Unit axis in the joint's frame.
    pub axis: [f64; 3],
    /// Lowest position, rad or m (`null` when unlimited).
    pub lower: Option<f64>,
    /// Highest position (`null` when unlimited).
    pub upper: Option<f64>,
    /// Largest speed, rad/s or m/s (`null` when not given).
    pub velocity: Option<f64>,
    /// Largest torque or force, N m or N (`null` when not given).
    pub effort: Option<f64>,
    /// The body it moves (links fixed to it merged).
    pub body: String,
    /// That body's mass, kg.
    pub mass: f64,
    /// The joint's position in the report's `q`.
    pub q: f64,
}

/// The tip frame at `q`, in the base link's frame.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TipReport {
    /// The tip link.
    pub name: String,
    /// Its origin, m.
    pub translation: [f64; 3],
    /// Its axes as the columns of a rotation matrix (row-major list of rows).
    pub rotation: [[f64; 3]; 3],
}

/// The inspection of one chain at one configuration.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Report {
    /// The URDF file.
    pub file: String,
    /// The robot's name.
    pub robot: String,
    /// The base link.
    pub base: String,
    /// The joints, base to tip.
    pub joints: Vec<JointReport>,
    /// Total moving mass, kg.
    pub total_mass: f64,
    /// The tip frame at `q`.
    pub tip: TipReport,
    /// `M(q)`, row-major, kg m² (kg for prismatic rows and columns).
    pub mass_matrix: Vec<Vec<f64>>,
    /// Gravity torques `g(q)` with gravity `(0, 0, −9.81)` m/s² in the base frame, N m.
    pub gravity: Vec<f64>,
}

/// `q` from text such as `0.1,-0.5,1e-3` (commas, spaces allowed around values).
pub fn parse_q(text: &str) -> Result<Vec<f64>, InspectError> {
    text.split(',')
        .enumerate()
        .map(|(index, t)| match t.trim().parse::<f64>() {
            Ok(x) if x.is_finite() => Ok(x),
            _ => Err(InspectError::QValue { index, value: t.trim().to_string() }),
        })
        .collect()
}

fn opt(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

/// Loads the chain `base → tip` of the URDF at `path` and reports it at `q`
/// (`None`: all zeros).
pub fn inspect(path: &Path, base: Option<&str>, tip: Option<&str>, q: Option<&[f64]>) -> Result<Report, InspectError> {
    let options = UrdfOptions::chain(base, tip);
    let model = Model::from_urdf_file(path, &options)?;
    report(&model, &path.display().to_string(), q)
}

/// The report of `model` (its tip frame) at `q`.
pub fn report(model: &Model, file: &str, q: Option<&[f64]>) -> Result<Report, InspectError> {
    let frame = model.tip_frame();
    let tip = model.frames()[frame].name.as_str();
    let n = model.nv();
    let zeros = vec![0.0; n];
    let q = q.unwrap_or(&zeros);
    let names: Vec<&str> = model.joints().iter().map(|j| j.name.as_str()).collect();
    if q.len() != n {
        return Err(InspectError::QLength { given: q.len(), expected: n, base: model.base_name().into(), tip: tip.into(), joints: names.join(", ") });
    }
    if let Some((index, v)) = q.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(InspectError::QValue { index, value: v.to_string() });
    }
    let mut data = Data::new(model);
    forward_kinematics(model, &mut data, q);
    let base = model.base_placement().inverse();
    let tip_m = base.compose(&frame_placement(model, &data, frame));
    let r = &tip_m.rotation;
    let rotation = [[r[(0, 0)], r[(0, 1)], r[(0, 2)]], [r[(1, 0)], r[(1, 1)], r[(1, 2)]], [r[(2, 0)], r[(2, 1)], r[(2, 2)]]];
    let m = crate::crba::crba(model, &mut data, q).clone();
    let g = crate::rnea::gravity(model, &mut data, q).clone();
    let joints = model
        .joints()
        .iter()
        .zip(q)
        .map(|(j, &qi)| JointReport {
            name: j.name.clone(),
            kind: j.kind.urdf_name().into(),
            axis: [j.axis.x, j.axis.y, j.axis.z],
            lower: opt(j.limits.lower),
            upper: opt(j.limits.upper),
            velocity: opt(j.limits.velocity),
            effort: opt(j.limits.effort),
            body: j.body_name.clone(),
            mass: j.inertia.mass,
            q: qi,
        })
        .collect();
    Ok(Report {
        file: file.into(),
        robot: model.name().into(),
        base: model.base_name().into(),
        joints,
        total_mass: model.total_mass(),
        tip: TipReport { name: tip.into(), translation: [tip_m.translation.x, tip_m.translation.y, tip_m.translation.z], rotation },
        mass_matrix: (0..n).map(|i| (0..n).map(|j| m[(i, j)]).collect()).collect(),
        gravity: g.iter().copied().collect(),
    })
}

fn limit(x: Option<f64>) -> String {
    x.map_or("-".into(), |v| format!("{v:.4}"))
}

impl Report {
    /// One JSON object (keys `joints`, `tip`, `mass_matrix`, `gravity`, and
    /// `file`, `robot`, `base`, `total_mass`); floats round-trip.
    pub fn json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    /// The report for a terminal.
    pub fn text(&self) -> String {
        let mut s = String::new();
        let n = self.joints.len();
        let _ = writeln!(s, "{} ({}): chain {} -> {}, {n} joints, moving mass {:.4} kg", self.file, self.robot, self.base, self.tip.name, self.total_mass);
        let _ = writeln!(
            s,
            "  {:<24} {:<10} {:>22} {:>9} {:>9} {:>9} {:>9} {:>9}  {:<22} {:>9}",
            "joint", "type", "axis", "lower", "upper", "velocity", "effort", "mass kg", "body", "q"
        );
        for j in &self.joints {
            let axis = format!("[{:.3}, {:.3}, {:.3}]", j.axis[0], j.axis[1], j.axis[2]);
            let _ = writeln!(
                s,
                "  {:<24} {:<10} {:>22} {:>9} {:>9} {:>9} {:>9} {:>9.4}  {:<22} {:>9.4}",
                j.name,
                j.kind,
                axis,
                limit(j.lower),
                limit(j.upper),
                limit(j.velocity),
                limit(j.effort),
                j.mass,
                j.body,
                j.q
            );
        }
        let t = &self.tip.translation;
        let _ = writeln!(s, "tip {} in {}: translation [{:.6}, {:.6}, {:.6}] m, rotation", self.tip.name, self.base, t[0], t[1], t[2]);
        for row in &self.tip.rotation {
            let _ = writeln!(s, "  [{:>9.6}, {:>9.6}, {:>9.6}]", row[0], row[1], row[2]);
        }
        let _ = writeln!(s, "mass matrix M(q):");
        for row in &self.mass_matrix {
            let cells: Vec<String> = row.iter().map(|x| format!("{x:>10.5}")).collect();
            let _ = writeln!(s, "  {}", cells.join(" "));
        }
        let cells: Vec<String> = self.gravity.iter().map(|x| format!("{x:.5}")).collect();
        let _ = writeln!(s, "gravity torques g(q) (gravity -9.81 m/s^2 along the base's z): [{}]", cells.join(", "));
        s
    }
}
