//! Which figures a run and a comparison get, and what each one shows: the
//! paper's Figures 4–6 (x, y, θ tracking, eq. 19 under a 30 % model error),
//! Figure 7 (the resultant F_z on the object against F_z^d, eq. 4), and
//! beyond the paper the contact forces F = (f1, λ1, f2, λ2) with moments μ_i,
//! the traction ratio |λ_i|/f_i, the joint torques τ, the adaptation
//! (‖Ŵ‖ of eq. 21, σ̂₀ = (M̂, Ĵ)) and the arms' distance to singularity.

use super::data::RunData;
use super::plot::{Figure, Panel, Series, Stroke, BLACK_INDEX};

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

fn panel(y_label: &str, series: Vec<Series>) -> Panel {
    Panel { y_label: y_label.into(), series }
}

fn figure(stem: &str, title: &str, caption: String, grid: (usize, usize), panels: Vec<Panel>) -> Figure {
    Figure { stem: stem.into(), title: title.into(), caption, x_label: T_LABEL.into(), grid, panels }
}

/// One of Figures 4–6: the pose coordinate against its plan, and the error e = z_d − z.
fn tracking(run: &RunData, stem: &str, axis: &str, sym: &str, unit: &str, err_unit: &str, err_scale: f64, paper: &str) -> Figure {
    let col = if axis == "theta" { "theta" } else { axis };
    let max = run.max_abs(&format!("e_{axis}")) * err_scale;
    let caption = format!(
        "{sym}: the plan {sym}_d (dashed) and the object's {sym} (solid); below, the error e_{sym} = {sym}_d − {sym}. Largest |e_{sym}| here: {max:.4} {err_unit} (the paper reports {paper})."
    );
    figure(
        stem,
        &format!("Fig. {}: {sym} tracking", &stem[3..4]),
        caption,
        (2, 1),
        vec![
            panel(
                &format!("{sym} [{unit}]"),
                vec![
                    line(run, &format!("actual {sym}"), col, 1.0, 0, Stroke::Solid),
                    line(run, &format!("desired {sym}_d"), &format!("{col}_d"), 1.0, BLACK_INDEX, Stroke::Dashed),
                ],
            ),
            panel(&format!("e_{sym} = {sym}_d − {sym} [{err_unit}]"), vec![line(run, "", &format!("e_{axis}"), err_scale, 3, Stroke::Solid)]),
        ],
    )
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
    figure(
        "fig7_resultant",
        "Fig. 7: resultant on the object, F_z = E F",
        "The total force and moment the two contacts apply to the object, about its centre (world axes): the controller's desired F_z^d (dashed) and the plant's actual F_z (solid). The paper's Figure 7 shows them going to zero at rest; with gravity along −Y, F_y holds the object's weight M g at rest.".into(),
        (3, 1),
        panels,
    )
}

/// The contact forces F = (f1, λ1, f2, λ2) of eq. 4 and the moments μ_i, with the desired F^d = E⁺ F_z^d.
fn contact_forces(run: &RunData) -> Figure {
    let pair = |a: &str, b: &str, ad: &str, bd: &str, sa: &str, sb: &str| {
        let mut s = vec![line(run, &format!("{sa} (contact 1)"), a, 1.0, 0, Stroke::Solid), line(run, &format!("{sb} (contact 2)"), b, 1.0, 3, Stroke::Solid)];
        if run.opt(ad).is_some() && run.opt(bd).is_some() {
            s.push(line(run, &format!("{sa}^d"), ad, 1.0, 0, Stroke::Dashed));
            s.push(line(run, &format!("{sb}^d"), bd, 1.0, 3, Stroke::Dashed));
        }
        s
    };
    figure(
        "contact_forces",
        "Contact forces",
        "Normal forces f_i (> 0 presses into the object, < 0 pulls), tangential forces λ_i along the face, and contact moments μ_i. Solid: the plant's; dashed: the controller's F^d = E⁺ F_z^d (eq. 7), which has no squeeze, so one normal force can turn tensile.".into(),
        (3, 1),
        vec![
            panel("f_i [N]", pair("f1", "f2", "f1_d", "f2_d", "f1", "f2")),
            panel("λ_i [N]", pair("lambda1", "lambda2", "lambda1_d", "lambda2_d", "λ1", "λ2")),
            panel("μ_i [N m]", vec![line(run, "μ1 (contact 1)", "mu1", 1.0, 0, Stroke::Solid), line(run, "μ2 (contact 2)", "mu2", 1.0, 3, Stroke::Solid)]),
        ],
    )
}

/// |λ_i|/f_i: the friction coefficient each contact would need; and |λ_i|/(μ f_i) when the plant has friction.
fn traction(run: &RunData) -> Figure {
    let names = [("traction1", "contact 1", 0), ("traction2", "contact 2", 3)];
    let finite_max = names.iter().filter_map(|(c, _, _)| run.opt(c)).flatten().filter(|v| v.is_finite()).fold(0.0f64, |m, v| m.max(*v));
    // above every finite value (so a clipped sample stands out), at most TRACTION_CLIP
    let clip = if finite_max > 0.0 { (1.2 * finite_max).min(TRACTION_CLIP) } else { TRACTION_CLIP };
    let mut clipped = 0usize;
    let mut series = Vec::new();
    for (c, label, color) in names {
        let y: Vec<f64> = run.col(c).iter().map(|v| if v.is_nan() { *v } else { v.min(clip) }).collect();
        clipped += run.col(c).iter().filter(|v| **v > clip).count();
        series.push(Series::new(format!("|λ|/f, {label}"), run.t(), &y, color, Stroke::Solid));
    }
    let mut panels = vec![panel("|λ_i| / f_i [-]", series)];
    let ratio = ["friction_ratio1", "friction_ratio2"];
    if ratio.iter().any(|c| run.opt(c).is_some_and(|v| v.iter().any(|x| x.is_finite()))) {
        let y1: Vec<f64> = run.col(ratio[0]).iter().map(|v| if v.is_nan() { *v } else { v.min(clip) }).collect();
        let y2: Vec<f64> = run.col(ratio[1]).iter().map(|v| if v.is_nan() { *v } else { v.min(clip) }).collect();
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
            "The friction coefficient each contact would need to hold without slipping. Values above {clip:.3}, and the infinite values where f_i ≤ 0 (the contact pulls or is free), are clipped and drawn at {clip:.3} ({clipped} samples clipped). A second panel, when the plant has friction, divides by the contact's friction coefficient: above 1 the contact slips."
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
        "How far each pad has slid along its face, and its separation from the face (> 0: the pad has lost contact).".into(),
        (2, 1),
        vec![
            panel("slip [mm]", vec![line(run, "contact 1", "slip1", 1e3, 0, Stroke::Solid), line(run, "contact 2", "slip2", 1e3, 3, Stroke::Solid)]),
            panel("gap [mm]", vec![line(run, "contact 1", "gap1", 1e3, 0, Stroke::Solid), line(run, "contact 2", "gap2", 1e3, 3, Stroke::Solid)]),
        ],
    ))
}

/// Every figure of a run, in the report's order.
pub fn run_figures(run: &RunData) -> Vec<Figure> {
    let mut figs = vec![
        tracking(run, "fig4_x", "x", "x", "m", "mm", 1e3, "5 mm"),
        tracking(run, "fig5_y", "y", "y", "m", "mm", 1e3, "0.6 mm"),
        tracking(run, "fig6_theta", "theta", "θ", "rad", "rad", 1.0, "0.015 rad"),
        resultant(run),
        contact_forces(run),
        traction(run),
        torques(run),
    ];
    figs.extend(adaptation(run));
    figs.extend(singularity(run));
    figs.extend(grasp_motion(run));
    figs
}

/// The overlay figures of a comparison: one curve per variant.
pub fn compare_figures(runs: &[(String, RunData)]) -> Vec<Figure> {
    let over =
        |col: &str, scale: f64| -> Vec<Series> { runs.iter().enumerate().map(|(k, (label, run))| line(run, label, col, scale, k, Stroke::Solid)).collect() };
    let torque_panels = (1..=6).map(|k| panel(&format!("τ{k} [N m]"), over(&format!("tau{k}"), 1.0))).collect();
    vec![
        figure(
            "compare_errors",
            "Tracking errors of the variants",
            "The tracking errors e = z_d − z of each variant (the paper reports at most 5 mm in x, 0.6 mm in y and 0.015 rad in θ).".into(),
            (3, 1),
            vec![panel("e_x [mm]", over("e_x", 1e3)), panel("e_y [mm]", over("e_y", 1e3)), panel("e_θ [rad]", over("e_theta", 1.0))],
        ),
        figure(
            "compare_normal_forces",
            "Normal forces of the variants",
            "The normal contact forces f_1 (left) and f_2 (right) of each variant; below zero the contact pulls.".into(),
            (2, 1),
            vec![panel("f1 [N]", over("f1", 1.0)), panel("f2 [N]", over("f2", 1.0))],
        ),
        figure(
            "compare_torques",
            "Joint torques of the variants",
            "The joint torques of each variant: arm 1 (τ1–τ3, left column) and arm 2 (τ4–τ6, right column), base to tip from top to bottom.".into(),
            (3, 2),
            reorder_columns(torque_panels),
        ),
    ]
}

/// Panels τ1..τ6 laid out row by row as (τ1 τ4), (τ2 τ5), (τ3 τ6).
fn reorder_columns(p: Vec<Panel>) -> Vec<Panel> {
    let mut slots: Vec<Option<Panel>> = p.into_iter().map(Some).collect();
    [0, 3, 1, 4, 2, 5].iter().filter_map(|&k| slots.get_mut(k).and_then(Option::take)).collect()
}
