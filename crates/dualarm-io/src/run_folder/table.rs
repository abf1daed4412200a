//! The short table of a run's summary, its figures beside the paper's: what
//! `dualarm run` prints and Python's `Run.table()` returns.

use dualarm::record::Summary;

use super::PAPER_MAX_ABS_ERROR;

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
    let rows: [(&str, &str, f64, String); 9] = [
        ("max |e_x|", "m", s.max_abs_error[0], num(p[0])),
        ("max |e_y|", "m", s.max_abs_error[1], num(p[1])),
        ("max |e_theta|", "rad", s.max_abs_error[2], num(p[2])),
        ("final |e_x|", "m", s.final_abs_error[0], "0 (no steady-state error)".into()),
        ("final |e_y|", "m", s.final_abs_error[1], "0".into()),
        ("final |e_theta|", "rad", s.final_abs_error[2], "0".into()),
        ("min f1", "N", s.min_normal_force[0], String::new()),
        ("min f2", "N", s.min_normal_force[1], String::new()),
        ("max |tau|", "N m", s.max_abs_torque, String::new()),
    ];
    let mut out = format!("{:<16} {:<4} {:>11}   {}\n", "", "unit", "this run", "paper");
    for (name, unit, v, paper) in rows {
        out.push_str(&format!("{name:<16} {unit:<4} {:>11}   {paper}\n", num(v)));
    }
    // a plant with a friction law: how near the cones the contacts came, how far they slid
    if s.max_friction_ratio.iter().any(|r| !r.is_nan()) {
        let friction = [
            ("max |l1|/(mu f1)", "1", s.max_friction_ratio[0]),
            ("max |l2|/(mu f2)", "1", s.max_friction_ratio[1]),
            ("max cone ratio 1", "1", s.max_cone_ratio[0]),
            ("max cone ratio 2", "1", s.max_cone_ratio[1]),
            ("max slip 1", "m", s.max_slip[0]),
            ("max slip 2", "m", s.max_slip[1]),
        ];
        for (name, unit, v) in friction {
            out.push_str(&format!("{name:<16} {unit:<4} {:>11}\n", num(v)));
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
            ("max N'F^d", "N", s.max_internal_force_d),
            ("N'(F-F^d) rms", "N", s.internal_force_error_rms),
            ("N'(F-F^d) max", "N", s.internal_force_error_max),
            ("N'(F-F^) rms", "N", s.internal_force_prediction_error_rms),
            ("N'(F-F^) max", "N", s.internal_force_prediction_error_max),
        ];
        for (name, unit, v) in squeeze {
            out.push_str(&format!("{name:<16} {unit:<4} {:>11}\n", num(v)));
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
