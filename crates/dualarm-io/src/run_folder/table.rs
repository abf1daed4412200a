//! The short table of a run's summary, its figures beside the paper's: what
//! `dualarm run` prints, Python's `Run.table()` returns and report.html shows.
//! Each row is a figure of the figure table ([`crate::figures`]), by name: its
//! value and unit are the table's, only the short label is this table's own.
//! [`rows`] chooses the rows once; [`render`] prints them, and the report
//! draws the same rows as HTML.

use dualarm::record::Summary;

use super::PAPER_MAX_ABS_ERROR;
use crate::figures::{figure, Figure, RunFigures};

/// What the paper's column says of a row.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Paper {
    /// The paper's largest error (Figs. 4–6), compared on the paper's scenario only.
    Value(f64),
    /// A remark ("0 (no steady-state error)").
    Text(&'static str),
    /// Nothing to compare.
    None,
}

/// One row of the table.
#[derive(Debug, Clone, Copy)]
pub struct Row {
    /// The short label (`max |e_x|`).
    pub label: &'static str,
    /// The label with Greek letters, for the report (`max |e_θ|`).
    pub html_label: &'static str,
    /// The figure it shows.
    pub figure: &'static Figure,
    /// The paper's column.
    pub paper: Paper,
}

fn row(label: &'static str, html_label: &'static str, name: &str, paper: Paper) -> Row {
    Row { label, html_label, figure: figure(name).unwrap_or_else(|| panic!("the figure table has no {name}")), paper }
}

/// The rows of a run's table: the tracking errors, the forces and torques;
/// with a friction law (`friction`) how near the cones the contacts came, how
/// far they slid and whether the object was held; with an F^d (`squeeze`)
/// the internal force asked for against the one delivered.
pub fn rows(friction: bool, squeeze: bool) -> Vec<Row> {
    let p = PAPER_MAX_ABS_ERROR;
    let mut out = vec![
        row("max |e_x|", "max |e_x|", "max_abs_error_x", Paper::Value(p[0])),
        row("max |e_y|", "max |e_y|", "max_abs_error_y", Paper::Value(p[1])),
        row("max |e_theta|", "max |e_θ|", "max_abs_error_theta", Paper::Value(p[2])),
        row("final |e_x|", "final |e_x|", "final_abs_error_x", Paper::Text("0 (no steady-state error)")),
        row("final |e_y|", "final |e_y|", "final_abs_error_y", Paper::Text("0")),
        row("final |e_theta|", "final |e_θ|", "final_abs_error_theta", Paper::Text("0")),
        row("min f1", "min f1", "min_normal_force_f1", Paper::None),
        row("min f2", "min f2", "min_normal_force_f2", Paper::None),
        row("max |tau|", "max |τ|", "max_abs_torque", Paper::None),
    ];
    if friction {
        out.extend([
            row("max |l1|/(mu f1)", "max |λ1|/(μ f1)", "max_friction_ratio1", Paper::None),
            row("max |l2|/(mu f2)", "max |λ2|/(μ f2)", "max_friction_ratio2", Paper::None),
            row("max cone ratio 1", "max cone ratio 1", "max_cone_ratio1", Paper::None),
            row("max cone ratio 2", "max cone ratio 2", "max_cone_ratio2", Paper::None),
            row("max slip 1", "max slip 1", "max_slip1", Paper::None),
            row("max slip 2", "max slip 2", "max_slip2", Paper::None),
            row("held", "held", "dropped_at", Paper::None),
        ]);
    }
    if squeeze {
        out.extend([
            row("max N'F^d", "max NᵀF^d", "max_internal_force_d", Paper::None),
            row("N'(F-F^d) rms", "Nᵀ(F − F^d) rms", "internal_force_error_rms", Paper::None),
            row("N'(F-F^d) max", "Nᵀ(F − F^d) max", "internal_force_error_max", Paper::None),
            row("N'(F-F^) rms", "Nᵀ(F − F̂) rms", "internal_force_prediction_error_rms", Paper::None),
            row("N'(F-F^) max", "Nᵀ(F − F̂) max", "internal_force_prediction_error_max", Paper::None),
        ]);
    }
    out
}

/// Whether a run's summary has the friction rows: its plant has a friction
/// law (the rigid grasp's ratios are NaN).
pub fn has_friction(s: &Summary) -> bool {
    s.max_friction_ratio.iter().any(|r| !r.is_nan())
}

/// Whether a run has the squeeze rows: its controller asked for an F^d.
pub fn has_squeeze(internal_force_error_rms: f64) -> bool {
    internal_force_error_rms.is_finite()
}

/// A row's value as the table shows it: 4 significant digits, "-" when not
/// finite; the `held` row as "yes" or "dropped at T s".
pub fn value_text(r: &Row, value: f64) -> String {
    if r.figure.name == "dropped_at" {
        return if value.is_nan() { "yes".into() } else { format!("dropped at {value:.4} s") };
    }
    num(value)
}

/// A number for a table: 4 significant digits, or "-" when not finite; a value
/// that rounds to zero prints without its sign (`0.000e0`, never `-0.000e0`).
pub fn num(x: f64) -> String {
    if x.is_finite() {
        sci(x)
    } else {
        "-".into()
    }
}

/// A finite number in the tables' scientific form (`7.059e-3`, 4 significant
/// digits); zero without a sign.
pub fn sci(x: f64) -> String {
    let s = format!("{x:.3e}");
    match s.strip_prefix('-') {
        Some(rest) if rest.starts_with("0.000e") => rest.to_string(),
        _ => s,
    }
}

/// The table of one run's summary; the paper's column when the run is the
/// paper's experiment (`paper_scenario`, [`super::is_paper_scenario`]), else a note.
pub fn render(s: &Summary, paper_scenario: bool) -> String {
    let f = RunFigures { summary: s, steps: s.steps };
    let (friction, squeeze) = (has_friction(s), has_squeeze(s.internal_force_error_rms));
    let head = if paper_scenario { "paper" } else { "paper: not compared (another scenario than the paper's)" };
    let mut out = format!("{:<16} {:<4} {:>11}   {head}\n", "", "unit", "this run");
    for r in rows(friction, squeeze) {
        let v = (r.figure.value)(&f).as_f64();
        let paper = match r.paper {
            Paper::Value(p) if paper_scenario => num(p),
            Paper::Text(t) if paper_scenario => t.to_string(),
            _ => String::new(),
        };
        let unit = if r.figure.name == "dropped_at" { "" } else { r.figure.unit };
        let line = format!("{:<16} {unit:<4} {:>11}   {paper}", r.label, value_text(&r, v));
        out.push_str(line.trim_end());
        out.push('\n');
    }
    if s.squeeze_infeasible_steps > 0 {
        out.push_str(&format!(
            "{:<16} {:<4} {:>11}   (max violation {} N)\n",
            "cones infeasible",
            "steps",
            s.squeeze_infeasible_steps,
            num(s.max_squeeze_violation)
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_section_names_figures_of_the_table() {
        // `row` panics on a name the figure table lacks
        assert_eq!(rows(true, true).len(), 9 + 7 + 5);
        let mut s = Summary::start();
        s.max_friction_ratio = [0.5, 0.5];
        s.internal_force_error_rms = 1.0;
        let text = render(&s, true);
        assert!(text.contains("held") && text.contains("N'(F-F^d) rms"), "{text}");
    }

    #[test]
    fn the_paper_column_only_for_the_papers_scenario() {
        let s = Summary::start();
        assert!(render(&s, true).contains("5.000e-3"));
        let other = render(&s, false);
        assert!(!other.contains("5.000e-3") && other.contains("not compared"), "{other}");
    }

    #[test]
    fn zero_has_no_sign() {
        assert_eq!(num(-0.0), "0.000e0");
        assert_eq!(num(-1e-300), "-1.000e-300");
        assert_eq!(num(-0.00001), "-1.000e-5");
    }
}
