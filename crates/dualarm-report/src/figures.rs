//! Which figures a run and a comparison get, and what each one shows: the
//! paper's Figures 4–6 (x, y, θ tracking, eq. 19 under a 30 % model error),
//! Figure 7 (the resultant F_z on the object against F_z^d, eq. 4), and
//! beyond the paper the contact forces F = (f1, λ1, f2, λ2) with moments n_i,
//! the traction ratio |λ_i|/f_i, the joint torques τ, the adaptation
//! (‖Ŵ‖ of eq. 21, σ̂₀ = (M̂, Ĵ)) and the arms' distance to singularity.

pub use crate::data::drop_time;
use crate::data::RunData;
use crate::plot::{value_color, Figure, Mark, Panel, Series, Stroke, BLACK_INDEX, PALETTE};

const T_LABEL: &str = "t [s]";
/// The traction ratio is drawn up to at most this value.
pub const TRACTION_CLIP: f64 = 5.0;

fn line(run: &RunData, label: &str, column: &str, scale: f64, color: usize, stroke: Stroke) -> Series {
    let y: Vec<f64> = run.col(column).iter().map(|v| v * scale).collect();
    Series::new(label, run.t(), &y, color, stroke)
}

fn constant(run: &RunData, label: &str, value: f64, color: usize) -> Series {
    let t = run.t();
    let ends = [t[0], t[t.len() - 1]];
    Series::new(label, &ends, &[value, value], color, Stroke::Dashed)
}

/// A column with the samples from the drop on set to NaN (not drawn).
fn masked(run: &RunData, column: &str) -> Vec<f64> {
    let mut y = run.col(column).to_vec();
    if let Some(td) = drop_time(run) {
        for (v, t) in y.iter_mut().zip(run.t()) {
            if *t >= td {
                *v = f64::NAN;
            }
        }
    }
    y
}

/// A curve of the samples while the object is held.
fn held_line(run: &RunData, label: &str, column: &str, color: usize) -> Series {
    Series::new(label, run.t(), &masked(run, column), color, Stroke::Solid)
}

/// The vertical line at the drop time, for every time plot of a dropped run.
fn drop_mark(run: &RunData, label: &str, color: usize) -> Option<Mark> {
    drop_time(run).map(|t| Mark { x: t, label: format!("{label}dropped at t = {t:.4} s"), color })
}

fn panel(y_label: &str, series: Vec<Series>) -> Panel {
    Panel::new(y_label, series)
}

fn figure(stem: &str, title: &str, caption: String, grid: (usize, usize), panels: Vec<Panel>) -> Figure {
    Figure { stem: stem.into(), title: title.into(), caption, x_label: T_LABEL.into(), grid, panels, marks: Vec::new() }
}

/// The samples after the planned path ends (t ≥ T, the object at rest at
/// z_f), when the run has some: their own panel, so the start transient does
/// not set its scale.
fn after_path(run: &RunData, column: &str) -> Option<Series> {
    let t_end = run.scenario.trajectory.duration;
    let t = run.t();
    let k = t.iter().position(|&v| v >= t_end)?;
    if t.len() - k < 2 {
        return None;
    }
    Some(Series::new("", &t[k..], &run.col(column)[k..], 3, Stroke::Solid))
}

/// One of Figures 4–6: the pose coordinate against its plan, the error
/// e = z_d − z, and the error after the path (at rest).
fn tracking(run: &RunData, stem: &str, axis: &str, sym: &str, unit: &str, paper: &str) -> Figure {
    let max = run.max_abs(&format!("e_{axis}"));
    let mut caption = format!(
        "{sym}: the plan {sym}_d (dashed, black) and the object's {sym} (solid); below, the error e_{sym} = {sym}_d − {sym}. Largest |e_{sym}| here: {} {unit} (the paper reports {paper}).",
        crate::format::sci(max)
    );
    let mut panels = vec![
        panel(
            &format!("{sym} [{unit}]"),
            vec![
                line(run, &format!("actual {sym}"), axis, 1.0, 0, Stroke::Solid),
                line(run, &format!("desired {sym}_d"), &format!("{axis}_d"), 1.0, BLACK_INDEX, Stroke::Dashed),
            ],
        ),
        panel(&format!("e_{sym} = {sym}_d − {sym} [{unit}]"), vec![line(run, "", &format!("e_{axis}"), 1.0, 3, Stroke::Solid)]),
    ];
    if let Some(s) = after_path(run, &format!("e_{axis}")) {
        let t_end = run.scenario.trajectory.duration;
        caption.push_str(&format!(" The third panel shows the error after the path ends (t ≥ T = {t_end} s, the object at rest), on its own scale."));
        panels.push(panel(&format!("e_{sym} at rest [{unit}]"), vec![s]));
    }
    let n = panels.len();
    figure(stem, &format!("Fig. {}: {sym} tracking", &stem[3..4]), caption, (n, 1), panels)
}

/// The start transient the after-transient panels leave out, s: the initial
/// offset's correction and the first contact forces (85 N and 12 N m at t = 0
/// on the reference run, 3.5 kN on the pads) are over by then.
pub const START_TRANSIENT: f64 = 0.1;

/// `series` from `t0` on (a constant's two ends moved to `t0`).
fn from_time(series: &Series, t0: f64) -> Series {
    let keep: Vec<usize> = (0..series.t.len()).filter(|&i| series.t[i] >= t0).collect();
    let mut out = Series { t: keep.iter().map(|&i| series.t[i]).collect(), y: keep.iter().map(|&i| series.y[i]).collect(), ..series.clone() };
    if out.t.len() < 2 && series.t.len() == 2 && series.y[0] == series.y[1] {
        out.t = vec![t0, series.t[1]];
        out.y = series.y.clone();
    }
    out
}

/// Each panel beside its samples after the start transient (t ≥
/// [`START_TRANSIENT`]), on its own scale: a grid of two columns. Without
/// samples after it (a short run, an object dropped before it) the panels alone.
fn with_after_transient(run: &RunData, panels: Vec<Panel>, caption: &mut String) -> ((usize, usize), Vec<Panel>) {
    let t = run.t();
    let rows = panels.len();
    let held_after = drop_time(run).is_none_or(|td| td > 2.0 * START_TRANSIENT);
    if t.iter().filter(|&&v| v >= START_TRANSIENT).count() < 2 || !held_after {
        return ((rows, 1), panels);
    }
    caption.push_str(&format!(
        " Right: the same from t = {START_TRANSIENT} s on, after the start transient, on its own scale (the transient sets the left column's)."
    ));
    let mut out = Vec::with_capacity(2 * rows);
    for p in panels {
        let tail = Panel {
            y_label: format!("{}, t ≥ {START_TRANSIENT} s", p.y_label),
            x_label: p.x_label.clone(),
            series: p.series.iter().map(|s| from_time(s, START_TRANSIENT)).collect(),
        };
        out.push(p);
        out.push(tail);
    }
    ((rows, 2), out)
}

/// Figure 7: the resultant force and moment on the object, F_z^d against F_z.
fn resultant(run: &RunData) -> Figure {
    let comps = [("x", "F_x [N]", "F_x"), ("y", "F_y [N]", "F_y"), ("m", "M_z [N m]", "M_z")];
    let panels = comps
        .iter()
        .map(|(c, label, sym)| {
            let mut s = vec![line(run, &format!("actual {sym}"), &format!("fz_{c}"), 1.0, 0, Stroke::Solid)];
            if run.opt(&format!("fzd_{c}")).is_some() {
                s.push(line(run, &format!("desired {sym}^d"), &format!("fzd_{c}"), 1.0, BLACK_INDEX, Stroke::Dashed));
            }
            panel(label, s)
        })
        .collect();
    let mut caption = String::from("The total force and moment the two contacts apply to the object, about its centre (world axes): the controller's desired F_z^d (dashed) and the plant's actual F_z (solid). The paper's Figure 7 shows them going to zero at rest; with gravity along −Y, F_y holds the object's weight M g at rest.");
    let (grid, panels) = with_after_transient(run, panels, &mut caption);
    figure("fig7_resultant", "Fig. 7: resultant on the object, F_z = E F", caption, grid, panels)
}

/// The contact forces F = (f1, λ1, f2, λ2) of eq. 4 and the contact moments n_i, with the desired F^d = E⁺ F_z^d.
fn contact_forces(run: &RunData) -> Figure {
    let pair = |a: &str, b: &str, ad: &str, bd: &str, sa: &str, sb: &str| {
        let mut s = vec![line(run, &format!("{sa} (contact 1)"), a, 1.0, 0, Stroke::Solid), line(run, &format!("{sb} (contact 2)"), b, 1.0, 3, Stroke::Solid)];
        if run.opt(ad).is_some() && run.opt(bd).is_some() {
            s.push(line(run, &format!("{sa}^d"), ad, 1.0, 0, Stroke::Dashed));
            s.push(line(run, &format!("{sb}^d"), bd, 1.0, 3, Stroke::Dashed));
        }
        s
    };
    let mut caption = String::from("Normal forces f_i (> 0 presses into the object, < 0 pulls), tangential forces λ_i along the face, and contact moments n_i (the moment each contact applies to the object; μ is kept for the friction coefficient). Solid: the plant's; dashed: the controller's F^d = E⁺ F_z^d (eq. 18), which has no squeeze, so one normal force can turn tensile.");
    let panels = vec![
        panel("f_i [N]", pair("f1", "f2", "f1_d", "f2_d", "f1", "f2")),
        panel("λ_i [N]", pair("lambda1", "lambda2", "lambda1_d", "lambda2_d", "λ1", "λ2")),
        panel("n_i [N m]", vec![line(run, "n1 (contact 1)", "mu1", 1.0, 0, Stroke::Solid), line(run, "n2 (contact 2)", "mu2", 1.0, 3, Stroke::Solid)]),
    ];
    let (grid, panels) = with_after_transient(run, panels, &mut caption);
    figure("contact_forces", "Contact forces", caption, grid, panels)
}

/// |λ_i|/f_i: the friction coefficient each contact would need; and |λ_i|/(μ f_i) when the plant has friction.
fn traction(run: &RunData) -> Figure {
    let names = [("traction1", "contact 1", 0), ("traction2", "contact 2", 3)];
    let finite_max = names.iter().flat_map(|(c, _, _)| masked(run, c)).filter(|v| v.is_finite()).fold(0.0f64, f64::max);
    // above every finite value (so a clipped sample stands out), at most TRACTION_CLIP
    let clip = if finite_max > 0.0 { (1.2 * finite_max).min(TRACTION_CLIP) } else { TRACTION_CLIP };
    let mut clipped = 0usize;
    let mut series = Vec::new();
    for (c, label, color) in names {
        let held = masked(run, c);
        let y: Vec<f64> = held.iter().map(|v| if v.is_nan() { *v } else { v.min(clip) }).collect();
        clipped += held.iter().filter(|v| **v > clip).count();
        series.push(Series::new(format!("|λ|/f, {label}"), run.t(), &y, color, Stroke::Solid));
    }
    series.push(constant(run, &format!("clip at {clip:.3} (values above drawn here)"), clip, BLACK_INDEX));
    let mut panels = vec![panel("|λ_i| / f_i [-]", series)];
    let ratio = ["friction_ratio1", "friction_ratio2"];
    if ratio.iter().any(|c| run.opt(c).is_some_and(|v| v.iter().any(|x| x.is_finite()))) {
        let y1: Vec<f64> = masked(run, ratio[0]).iter().map(|v| if v.is_nan() { *v } else { v.min(clip) }).collect();
        let y2: Vec<f64> = masked(run, ratio[1]).iter().map(|v| if v.is_nan() { *v } else { v.min(clip) }).collect();
        panels.push(panel(
            "|λ_i| / (μ f_i) [-]",
            vec![
                Series::new("contact 1", run.t(), &y1, 0, Stroke::Solid),
                Series::new("contact 2", run.t(), &y2, 3, Stroke::Solid),
                constant(run, "slip limit", 1.0, BLACK_INDEX),
            ],
        ));
    }
    let n = panels.len();
    figure(
        "traction",
        "Traction ratio |λ_i| / f_i",
        format!(
            "The friction coefficient each contact would need to hold without slipping. Values above {clip:.3}, and the infinite values where f_i ≤ 0 (the contact pulls or is free), are clipped and drawn at {clip:.3}, the dashed line ({clipped} samples clipped). A second panel, when the plant has friction, divides by the contact's friction coefficient: above 1 the contact slips."
        ),
        (n, 1),
        panels,
    )
}

/// The joint torques τ of eq. 19, per arm.
fn torques(run: &RunData) -> Figure {
    let arm = |k0: usize| (0..3).map(|k| line(run, &format!("τ{}", k0 + k), &format!("tau{}", k0 + k), 1.0, k, Stroke::Solid)).collect();
    figure(
        "torques",
        "Joint torques",
        format!(
            "The controller's joint torques τ (eq. 19), arm 1 (left) and arm 2 (right), joints from base to tip. Largest |τ| here: {:.3} N m.",
            (1..=6).map(|k| run.max_abs(&format!("tau{k}"))).fold(0.0, f64::max)
        ),
        (2, 1),
        vec![panel("τ, arm 1 [N m]", arm(1)), panel("τ, arm 2 [N m]", arm(4))],
    )
}

/// The adaptation: ‖Ŵ‖ (eq. 21) and the object estimate σ̂₀ = (M̂, Ĵ) against the true M and J.
fn adaptation(run: &RunData) -> Option<Figure> {
    let mut panels = Vec::new();
    if run.opt("w_hat_norm").is_some() {
        panels.push(panel("‖Ŵ‖ [-]", vec![line(run, "", "w_hat_norm", 1.0, 4, Stroke::Solid)]));
    }
    let o = &run.scenario.object;
    let j_true = o.inertia.unwrap_or(o.mass * (o.width * o.width + o.height * o.height) / 12.0);
    if run.opt("m_hat").is_some() {
        panels.push(panel("estimated M [kg]", vec![line(run, "estimate", "m_hat", 1.0, 0, Stroke::Solid), constant(run, "true M", o.mass, BLACK_INDEX)]));
    }
    if run.opt("j_hat").is_some() {
        panels.push(panel("estimated J [kg m²]", vec![line(run, "estimate", "j_hat", 1.0, 2, Stroke::Solid), constant(run, "true J", j_true, BLACK_INDEX)]));
    }
    if panels.is_empty() {
        return None;
    }
    let n = panels.len();
    Some(figure(
        "adaptation",
        "Adaptation",
        "The RBF network's weights (Frobenius norm ‖Ŵ‖, eq. 21) and the adaptive object model σ̂₀ = (M̂, Ĵ) against the plant's true mass and inertia (dashed). Controllers without a network or object model keep these constant.".into(),
        (n, 1),
        panels,
    ))
}

/// σ_min(J_i): how far each arm is from a singular pose.
fn singularity(run: &RunData) -> Option<Figure> {
    run.opt("sigma_min1")?;
    run.opt("sigma_min2")?;
    Some(figure(
        "singularity",
        "Distance to singularity",
        format!(
            "The smallest singular value of each arm's tip Jacobian J_i; a run ends when it falls below {} m (plant.sigma_min).",
            run.scenario.plant.sigma_min
        ),
        (1, 1),
        vec![panel("σ_min(J_i) [m]", vec![line(run, "arm 1", "sigma_min1", 1.0, 0, Stroke::Solid), line(run, "arm 2", "sigma_min2", 1.0, 3, Stroke::Solid)])],
    ))
}

/// Slip along the face and gap from it, when the plant lets the grasp move.
fn grasp_motion(run: &RunData) -> Option<Figure> {
    let any = |c: &str| run.opt(c).is_some_and(|v| v.iter().any(|x| x.is_finite() && *x != 0.0));
    if !(any("slip1") || any("slip2") || any("gap1") || any("gap2")) {
        return None;
    }
    Some(figure(
        "grasp_motion",
        "Slip and gap at the contacts",
        format!(
            "How far each pad has slid along its face, and its separation from the face (> 0: the pad has lost contact).{}",
            drop_time(run)
                .map_or(String::new(), |t| format!(" The object was dropped at t = {t} s: the samples after it are not drawn (the pads no longer hold it)."))
        ),
        (2, 1),
        vec![
            panel("slip [m]", vec![held_line(run, "contact 1", "slip1", 0), held_line(run, "contact 2", "slip2", 3)]),
            panel("gap [m]", vec![held_line(run, "contact 1", "gap1", 0), held_line(run, "contact 2", "gap2", 3)]),
        ],
    ))
}

/// Every figure of a run, in the report's order.
pub fn run_figures(run: &RunData) -> Vec<Figure> {
    let mut figs = vec![
        tracking(run, "fig4_x", "x", "x", "m", "5.000e-3 m"),
        tracking(run, "fig5_y", "y", "y", "m", "6.000e-4 m"),
        tracking(run, "fig6_theta", "theta", "θ", "rad", "1.500e-2 rad"),
        resultant(run),
        contact_forces(run),
        traction(run),
        torques(run),
    ];
    figs.extend(adaptation(run));
    figs.extend(singularity(run));
    figs.extend(grasp_motion(run));
    if let Some(mark) = drop_mark(run, "object ", 7) {
        for f in &mut figs {
            f.marks.push(mark.clone());
        }
    }
    figs
}

/// The colours of the variants of one comparison: each variant's
/// [`value_color`], so a value keeps its colour in every compare; a variant
/// whose colour another has taken gets the next free one.
pub fn variant_colors(labels: &[&str]) -> Vec<usize> {
    let n = PALETTE.len() - 1;
    let mut taken = Vec::with_capacity(labels.len());
    for l in labels {
        let mut c = value_color(l);
        for k in 0..n {
            let candidate = (value_color(l) + k) % n;
            if !taken.contains(&candidate) {
                c = candidate;
                break;
            }
        }
        taken.push(c);
    }
    taken
}

/// The overlay figures of a comparison: one curve per variant.
pub fn compare_figures(runs: &[(String, RunData)]) -> Vec<Figure> {
    let labels: Vec<&str> = runs.iter().map(|(l, _)| l.as_str()).collect();
    let colors = variant_colors(&labels);
    let over = |col: &str| -> Vec<Series> { runs.iter().zip(&colors).map(|((label, run), &c)| line(run, label, col, 1.0, c, Stroke::Solid)).collect() };
    let log_over = |col: &str| -> Vec<Series> {
        runs.iter()
            .zip(&colors)
            .map(|((label, run), &c)| {
                let y: Vec<f64> = run.col(col).iter().map(|v| if *v == 0.0 { f64::NAN } else { v.abs().log10() }).collect();
                Series::new(label, run.t(), &y, c, Stroke::Solid)
            })
            .collect()
    };
    let marks: Vec<Mark> = runs.iter().zip(&colors).filter_map(|((label, run), &c)| drop_mark(run, &format!("{label}: "), c)).collect();
    let torque_panels = (1..=6).map(|k| panel(&format!("τ{k} [N m]"), over(&format!("tau{k}")))).collect();
    let mut figs = vec![
        figure(
            "compare_errors",
            "Tracking errors of the variants",
            "The tracking errors e = z_d − z of each variant (the paper reports at most 5.000e-3 m in x, 6.000e-4 m in y and 1.500e-2 rad in θ). Each variant's colour follows from its value, the same in every comparison.".into(),
            (3, 1),
            vec![panel("e_x [m]", over("e_x")), panel("e_y [m]", over("e_y")), panel("e_θ [rad]", over("e_theta"))],
        ),
        figure(
            "compare_errors_log",
            "Tracking errors of the variants, log scale",
            "log₁₀ |e| of each variant, so errors many decades apart (1e-10 m beside 1e-4 m) each show; an exact zero is not drawn.".into(),
            (3, 1),
            vec![panel("log₁₀ |e_x / 1 m|", log_over("e_x")), panel("log₁₀ |e_y / 1 m|", log_over("e_y")), panel("log₁₀ |e_θ / 1 rad|", log_over("e_theta"))],
        ),
        figure(
            "compare_normal_forces",
            "Normal forces of the variants",
            "The normal contact forces f_1 (top) and f_2 (bottom) of each variant; below zero the contact pulls.".into(),
            (2, 1),
            vec![panel("f1 [N]", over("f1")), panel("f2 [N]", over("f2"))],
        ),
        figure(
            "compare_torques",
            "Joint torques of the variants",
            "The joint torques of each variant: arm 1 (τ1–τ3, left column) and arm 2 (τ4–τ6, right column), base to tip from top to bottom.".into(),
            (3, 2),
            reorder_columns(torque_panels),
        ),
    ];
    for f in &mut figs {
        f.marks.clone_from(&marks);
    }
    figs
}

/// Panels τ1..τ6 laid out row by row as (τ1 τ4), (τ2 τ5), (τ3 τ6).
fn reorder_columns(p: Vec<Panel>) -> Vec<Panel> {
    let mut slots: Vec<Option<Panel>> = p.into_iter().map(Some).collect();
    [0, 3, 1, 4, 2, 5].iter().filter_map(|&k| slots.get_mut(k).and_then(Option::take)).collect()
}
