//! The short table of a run's summary, its figures beside the paper's: what
//! `dualarm run` prints and Python's `Run.table()` returns. Each row is a
//! figure of the figure table ([`crate::figures`]), by name: its value and
//! unit are the table's, only the short label is this table's own.

use dualarm::record::Summary;

use super::PAPER_MAX_ABS_ERROR;
use crate::figures::{figure, RunFigures};

/// The value of figure `name` (NaN for a name the figure table lacks: a
/// programming error the table's test catches).
fn value(s: &Summary, name: &str) -> f64 {
    let f = RunFigures { summary: s, steps: s.steps };
    figure(name).map_or(f64::NAN, |fig| (fig.value)(&f).as_f64())
}

/// A number for a table: 4 significant digits, or "-" when not finite.
pub fn num(x: f64) -> String {
    if x.is_finite() {
        format!("{x:.3e}")
    } else {
        "-".into()
    }
}

/// The table of one run's summary.
pub fn render(s: &Summary) -> String {
    let p = PAPER_MAX_ABS_ERROR;
    let rows: [(&str, &str, String); 9] = [
        ("max |e_x|", "max_abs_error_x", num(p[0])),
        ("max |e_y|", "max_abs_error_y", num(p[1])),
        ("max |e_theta|", "max_abs_error_theta", num(p[2])),
        ("final |e_x|", "final_abs_error_x", "0 (no steady-state error)".into()),
        ("final |e_y|", "final_abs_error_y", "0".into()),
        ("final |e_theta|", "final_abs_error_theta", "0".into()),
        ("min f1", "min_normal_force_f1", String::new()),
        ("min f2", "min_normal_force_f2", String::new()),
        ("max |tau|", "max_abs_torque", String::new()),
    ];
    let mut out = format!("{:<16} {:<4} {:>11}   {}\n", "", "unit", "this run", "paper");
    for (label, name, paper) in rows {
        let unit = figure(name).map_or("?", |f| f.unit);
        out.push_str(&format!("{label:<16} {unit:<4} {:>11}   {paper}\n", num(value(s, name))));
    }
    // a plant with a friction law: how near the cones the contacts came, how far they slid
    if s.max_friction_ratio.iter().any(|r| !r.is_nan()) {
        let friction = [
            ("max |l1|/(mu f1)", "max_friction_ratio1"),
            ("max |l2|/(mu f2)", "max_friction_ratio2"),
            ("max cone ratio 1", "max_cone_ratio1"),
            ("max cone ratio 2", "max_cone_ratio2"),
            ("max slip 1", "max_slip1"),
            ("max slip 2", "max_slip2"),
        ];
        for (label, name) in friction {
            let unit = figure(name).map_or("?", |f| f.unit);
            out.push_str(&format!("{label:<16} {unit:<4} {:>11}\n", num(value(s, name))));
        }
        let held = match s.dropped_at {
            Some(t) => format!("dropped at {t:.4} s"),
            None => "yes".into(),
        };
        out.push_str(&format!("{:<16} {:<4} {:>11}\n", "held", "", held));
    }
    // a controller with F^d: the internal force it asked for against the one delivered
    if s.internal_force_error_rms.is_finite() {
        let squeeze = [
            ("max N'F^d", "max_internal_force_d"),
            ("N'(F-F^d) rms", "internal_force_error_rms"),
            ("N'(F-F^d) max", "internal_force_error_max"),
            ("N'(F-F^) rms", "internal_force_prediction_error_rms"),
            ("N'(F-F^) max", "internal_force_prediction_error_max"),
        ];
        for (label, name) in squeeze {
            let unit = figure(name).map_or("?", |f| f.unit);
            out.push_str(&format!("{label:<16} {unit:<4} {:>11}\n", num(value(s, name))));
        }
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
    fn every_row_is_a_figure_of_the_table() {
        let mut s = Summary::start();
        s.max_friction_ratio = [0.5, 0.5];
        s.internal_force_error_rms = 1.0;
        let text = render(&s);
        assert!(!text.contains(" ? "), "a row names a figure the table lacks:\n{text}");
    }
}
