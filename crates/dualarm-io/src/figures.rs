//! The figures of a run, in one table: each figure's name (the column of
//! `comparison.csv` and `results.csv`), its place in `summary.json`, its unit,
//! its meaning and its value from the run's [`Summary`]. `summary.json`, both
//! CSV tables, the command line's table and Python's `Run.summary` all take
//! their figures from [`FIGURES`], so a figure has one name and one definition.

use dualarm::record::Summary;

/// A figure's value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FigureValue {
    /// A number (NaN or infinite where undefined: `null` in JSON, `NaN`/`inf` in CSV).
    Number(f64),
    /// A count.
    Count(usize),
    /// Not a figure of this run (a saturation fraction without torque limits):
    /// left out of `summary.json`, `NaN` in a CSV row.
    Absent,
}

impl FigureValue {
    /// The value as a number (`NaN` when absent).
    pub fn as_f64(&self) -> f64 {
        match *self {
            FigureValue::Number(v) => v,
            FigureValue::Count(n) => n as f64,
            FigureValue::Absent => f64::NAN,
        }
    }

    /// The value as a CSV field: Rust's shortest round-trip form, a count as
    /// an integer, `NaN` when absent.
    pub fn csv(&self) -> String {
        match *self {
            FigureValue::Number(v) => v.to_string(),
            FigureValue::Count(n) => n.to_string(),
            FigureValue::Absent => f64::NAN.to_string(),
        }
    }
}

/// What a run's figures are computed from: its summary and the steps it took.
#[derive(Debug, Clone, Copy)]
pub struct RunFigures<'a> {
    /// The summary of every sample.
    pub summary: &'a Summary,
    /// Steps taken ([`steps_taken`]).
    pub steps: usize,
}

/// Steps a run took: the planned ones when it reached its end, else the
/// samples it recorded (a run that fails at step k has recorded steps 0 … k − 1).
pub fn steps_taken(summary: &Summary, planned_steps: usize, stopped_early: bool) -> usize {
    if stopped_early {
        summary.steps
    } else {
        planned_steps
    }
}

/// One figure of a run.
#[derive(Debug, Clone, Copy)]
pub struct Figure {
    /// Its name as a CSV column (`comparison.csv`, `results.csv`) and in Python.
    pub name: &'static str,
    /// Its place in `summary.json`: dotted keys, `[i]` for an array entry.
    pub json: &'static str,
    /// SI unit ("1" when dimensionless, "steps" for a count).
    pub unit: &'static str,
    /// What it is.
    pub meaning: &'static str,
    /// Its value.
    pub value: fn(&RunFigures) -> FigureValue,
}

fn num(v: f64) -> FigureValue {
    FigureValue::Number(v)
}

fn saturation(f: &RunFigures, joint: usize) -> FigureValue {
    f.summary.saturation_fraction().map_or(FigureValue::Absent, |s| num(s[joint]))
}

/// The learning object laws' certificate; absent (not NaN) for the paper's law,
/// so today's summary.json keeps its keys.
fn excitation(f: &RunFigures) -> FigureValue {
    if f.summary.final_excitation.is_nan() {
        FigureValue::Absent
    } else {
        num(f.summary.final_excitation)
    }
}

macro_rules! figures {
    ($( $name:literal, $json:literal, $unit:literal, $meaning:literal => |$f:ident| $value:expr; )*) => {
        /// Every figure of a run, in the order of `summary.json` and the CSV columns.
        pub const FIGURES: [Figure; [$($name),*].len()] = [$(Figure { name: $name, json: $json, unit: $unit, meaning: $meaning, value: |$f| $value }),*];
    };
}

figures! {
    "max_abs_error_x", "max_abs_error.x", "m", "largest |e_x| while the object is held (the whole run on the rigid grasp)" => |f| num(f.summary.max_abs_error[0]);
    "max_abs_error_y", "max_abs_error.y", "m", "largest |e_y| while held" => |f| num(f.summary.max_abs_error[1]);
    "max_abs_error_theta", "max_abs_error.theta", "rad", "largest |e_θ| while held" => |f| num(f.summary.max_abs_error[2]);
    "final_abs_error_x", "final_abs_error.x", "m", "|e_x| at the last sample" => |f| num(f.summary.final_abs_error[0]);
    "final_abs_error_y", "final_abs_error.y", "m", "|e_y| at the last sample" => |f| num(f.summary.final_abs_error[1]);
    "final_abs_error_theta", "final_abs_error.theta", "rad", "|e_θ| at the last sample" => |f| num(f.summary.final_abs_error[2]);
    "min_normal_force_f1", "min_normal_force.f1", "N", "smallest normal force f_1 while held (< 0: contact 1 pulls)" => |f| num(f.summary.min_normal_force[0]);
    "min_normal_force_f2", "min_normal_force.f2", "N", "smallest normal force f_2 while held (< 0: contact 2 pulls)" => |f| num(f.summary.min_normal_force[1]);
    "max_abs_torque", "max_abs_torque", "N m", "largest |τ_j| over every joint and sample" => |f| num(f.summary.max_abs_torque);
    "steps", "steps", "steps", "integration steps (or control periods) taken: the planned ones for a run that reached its end" => |f| FigureValue::Count(f.steps);
    "max_friction_ratio1", "max_friction_ratio.1", "1", "largest |λ_1|/(μ f_1): above 1 contact 1 slides (NaN on the rigid grasp)" => |f| num(f.summary.max_friction_ratio[0]);
    "max_friction_ratio2", "max_friction_ratio.2", "1", "largest |λ_2|/(μ f_2) (NaN on the rigid grasp)" => |f| num(f.summary.max_friction_ratio[1]);
    "max_slip1", "max_slip.1", "m", "largest slip of contact 1 along its face (0 on the rigid grasp)" => |f| num(f.summary.max_slip[0]);
    "max_slip2", "max_slip.2", "m", "largest slip of contact 2 along its face (0 on the rigid grasp)" => |f| num(f.summary.max_slip[1]);
    "max_gap1", "max_gap.1", "m", "largest separation of pad 1 from its face (0 on the rigid grasp)" => |f| num(f.summary.max_gap[0]);
    "max_gap2", "max_gap.2", "m", "largest separation of pad 2 from its face (0 on the rigid grasp)" => |f| num(f.summary.max_gap[1]);
    "dropped_at", "dropped_at", "s", "when the object left the pads (NaN: never)" => |f| num(f.summary.dropped_at.unwrap_or(f64::NAN));
    "saturation_fraction1", "saturation_fraction[0]", "1", "share of samples with joint 1 at its torque limit (with actuators.torque_limit)" => |f| saturation(f, 0);
    "saturation_fraction2", "saturation_fraction[1]", "1", "share of samples with joint 2 at its torque limit" => |f| saturation(f, 1);
    "saturation_fraction3", "saturation_fraction[2]", "1", "share of samples with joint 3 at its torque limit" => |f| saturation(f, 2);
    "saturation_fraction4", "saturation_fraction[3]", "1", "share of samples with joint 4 at its torque limit" => |f| saturation(f, 3);
    "saturation_fraction5", "saturation_fraction[4]", "1", "share of samples with joint 5 at its torque limit" => |f| saturation(f, 4);
    "saturation_fraction6", "saturation_fraction[5]", "1", "share of samples with joint 6 at its torque limit" => |f| saturation(f, 5);
    "max_cone_ratio1", "max_cone_ratio.1", "1", "largest wrench-cone ratio of pad 1 while held: inside the cone ≤ 1 (NaN on the rigid grasp)" => |f| num(f.summary.max_cone_ratio[0]);
    "max_cone_ratio2", "max_cone_ratio.2", "1", "largest wrench-cone ratio of pad 2 while held" => |f| num(f.summary.max_cone_ratio[1]);
    "max_internal_force_d", "squeeze.max_internal_force_d", "N", "largest internal (squeeze) force asked for, Nᵀ F^d, while held" => |f| num(f.summary.max_internal_force_d);
    "internal_force_error_rms", "squeeze.internal_force_error_rms", "N", "RMS of the internal force delivered minus asked, Nᵀ (F − F^d), while held" => |f| num(f.summary.internal_force_error_rms);
    "internal_force_error_max", "squeeze.internal_force_error_max", "N", "largest |Nᵀ (F − F^d)| while held" => |f| num(f.summary.internal_force_error_max);
    "internal_force_prediction_error_rms", "squeeze.internal_force_prediction_error_rms", "N", "RMS of the internal force delivered minus the controller's prediction, Nᵀ (F − F̂) (auto, optimal)" => |f| num(f.summary.internal_force_prediction_error_rms);
    "internal_force_prediction_error_max", "squeeze.internal_force_prediction_error_max", "N", "largest |Nᵀ (F − F̂)|" => |f| num(f.summary.internal_force_prediction_error_max);
    "squeeze_infeasible_steps", "squeeze.infeasible_steps", "samples", "samples where no internal wrench kept both pads inside their cones (optimal)" => |f| FigureValue::Count(f.summary.squeeze_infeasible_steps);
    "max_squeeze_violation", "squeeze.max_violation", "N", "the optimal squeeze's largest least violation of the cones" => |f| num(f.summary.max_squeeze_violation);
    "final_excitation", "final_excitation", "N² s", "the object law's excitation certificate at the last sample (column excitation; absent for the paper's law)" => |f| excitation(f);
}

/// The figure named `name`.
pub fn figure(name: &str) -> Option<&'static Figure> {
    FIGURES.iter().find(|f| f.name == name)
}

/// Every figure's value for a run, in the order of [`FIGURES`].
pub fn values(f: &RunFigures) -> [FigureValue; FIGURES.len()] {
    let mut out = [FigureValue::Absent; FIGURES.len()];
    for (o, fig) in out.iter_mut().zip(&FIGURES) {
        *o = (fig.value)(f);
    }
    out
}

/// The figures' CSV fields for a run that did not build (no summary): `NaN` each.
pub fn unbuilt_csv() -> Vec<String> {
    FIGURES.iter().map(|_| f64::NAN.to_string()).collect()
}

/// The markdown table of the figures (name, summary.json key, unit, meaning), as docs/outputs.md holds it.
pub fn markdown_table() -> String {
    let mut out = String::from("| column | summary.json | unit | meaning |\n|---|---|---|---|\n");
    for f in &FIGURES {
        out.push_str(&format!("| `{}` | `{}` | {} | {} |\n", f.name, f.json, f.unit, f.meaning.replace('|', "\\|")));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_json_places_are_unique() {
        for (i, a) in FIGURES.iter().enumerate() {
            for b in &FIGURES[..i] {
                assert_ne!(a.name, b.name);
                assert_ne!(a.json, b.json);
            }
        }
    }

    #[test]
    fn steps_taken_are_the_planned_ones_at_the_end_and_the_samples_before() {
        let mut s = Summary::start();
        s.steps = 7;
        assert_eq!(steps_taken(&s, 200, false), 200);
        assert_eq!(steps_taken(&s, 200, true), 7);
    }
}
