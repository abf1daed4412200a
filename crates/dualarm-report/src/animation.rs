//! The data the report's animation draws: the run's geometry (bases, link
//! lengths, object size, contact offsets Y_i of eq. 1) and, for at most
//! [`MAX_FRAMES`] evenly spaced samples, the pose z, the planned pose z_d, the
//! joint angles q, the contact forces (f_i, λ_i) and whether the object is
//! still held (when recorded). The page's script
//! (`animation.js`) rebuilds the arms by forward kinematics.

use serde_json::{json, Value};

use crate::data::RunData;

/// The most frames a run's animation holds.
pub const MAX_FRAMES: usize = 1500;

/// The columns a frame carries, and the decimals each keeps (µm and µrad, 0.1 mN).
const FRAME_COLUMNS: [(&str, i32); 17] = [
    ("t", 5),
    ("x", 6),
    ("y", 6),
    ("theta", 6),
    ("x_d", 6),
    ("y_d", 6),
    ("theta_d", 6),
    ("q1", 6),
    ("q2", 6),
    ("q3", 6),
    ("q4", 6),
    ("q5", 6),
    ("q6", 6),
    ("f1", 4),
    ("lambda1", 4),
    ("f2", 4),
    ("lambda2", 4),
];

/// Row indices of at most `max_frames` evenly spaced samples, first and last included.
pub fn frame_indices(n: usize, max_frames: usize) -> Vec<usize> {
    if n == 0 {
        return Vec::new();
    }
    let stride = n.div_ceil(max_frames.max(2) - 1).max(1);
    let mut idx: Vec<usize> = (0..n).step_by(stride).collect();
    if idx.last() != Some(&(n - 1)) {
        idx.push(n - 1);
    }
    idx
}

/// `v` rounded to `decimals` decimals (JSON null when not finite).
fn rounded(v: f64, decimals: i32) -> Value {
    // 10^d is exact for d <= 22, so the quotient is the double nearest the decimal
    let p = 10f64.powi(decimals);
    if v.is_finite() {
        json!((v * p).round() / p)
    } else {
        Value::Null
    }
}

/// The force-arrow scale of an animation, m of arrow per N: a round number
/// (1, 2 or 5 × 10^k N per 0.1 m of arrow) with the largest contact force of
/// all `runs` drawn at most 0.3 m long, so the variants of one compare share it.
pub fn arrow_scale(runs: &[&RunData]) -> f64 {
    let fmax = runs
        .iter()
        .flat_map(|r| ["f1", "lambda1", "f2", "lambda2"].into_iter().flat_map(move |c| r.col(c).iter()))
        .filter(|v| v.is_finite())
        .fold(0.0f64, |m, v| m.max(v.abs()));
    round_scale(fmax)
}

/// m per N such that 0.1 m of arrow is a round force (1, 2 or 5 × 10^k N)
/// and `fmax` is drawn between 0.12 and 0.3 m long (0 when `fmax` is 0).
pub fn round_scale(fmax: f64) -> f64 {
    if fmax <= 0.0 || !fmax.is_finite() {
        return 0.0;
    }
    0.1 / super::plot::ticks::nice_step(fmax, 3)
}

/// The animation data of one run, labelled; `m_per_n` is the force-arrow scale ([`arrow_scale`]).
pub fn run_animation(label: &str, run: &RunData, max_frames: usize, m_per_n: f64) -> Value {
    let idx = frame_indices(run.len(), max_frames);
    let mut frames = serde_json::Map::new();
    for (name, decimals) in FRAME_COLUMNS {
        let col = run.col(name);
        frames.insert(name.to_string(), Value::Array(idx.iter().map(|&i| rounded(col[i], decimals)).collect()));
    }
    if let Some(held) = run.opt("held") {
        frames.insert("held".into(), Value::Array(idx.iter().map(|&i| rounded(held[i], 0)).collect()));
    }
    let sc = &run.scenario;
    let lengths = |links: &[dualarm::arm::Link]| links.iter().map(|l| l.length).collect::<Vec<_>>();
    json!({
        "label": label,
        "geometry": {
            "bases": [sc.arms.left.base, sc.arms.right.base],
            "links": [lengths(&sc.arms.left.links), lengths(&sc.arms.right.links)],
            "width": sc.object.width,
            "height": sc.object.height,
            "offsets": sc.grasp.offsets,
            "tip_angles": sc.grasp.tip_angles,
            // the finger pads of the friction plant (half their width along the face), drawn at the tips
            "pad_half_width": matches!(sc.plant.kind, dualarm::scenario::PlantKind::Friction).then_some(sc.plant.friction.half_width),
        },
        "m_per_n": m_per_n,
        "frames": frames,
    })
}

/// The page's JSON, safe inside a `<script>` element (no `</` sequence).
pub fn script_json(v: &Value) -> String {
    v.to_string().replace("</", "<\\/")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frames_are_bounded_and_keep_both_ends() {
        for n in [1, 2, 10, 1499, 1500, 1501, 3001, 100_000] {
            let idx = frame_indices(n, MAX_FRAMES);
            assert!(idx.len() <= MAX_FRAMES, "n = {n}: {} frames", idx.len());
            assert_eq!(idx[0], 0);
            assert_eq!(*idx.last().unwrap(), n - 1);
            assert!(idx.windows(2).all(|w| w[0] < w[1]));
        }
    }

    #[test]
    fn the_arrow_scale_is_round_and_keeps_arrows_short() {
        for fmax in [0.3, 1.0, 7.0, 45.0, 260.0, 1234.0, 9.99e4] {
            let s = round_scale(fmax);
            let newtons = 0.1 / s;
            let mantissa = newtons / 10f64.powf(newtons.log10().floor());
            assert!([1.0, 2.0, 5.0, 10.0].iter().any(|m| (mantissa - m).abs() < 1e-9), "{fmax}: {newtons} N per 0.1 m");
            let longest = fmax * s;
            assert!((0.12 - 1e-12..=0.3 + 1e-12).contains(&longest), "{fmax}: longest arrow {longest} m");
        }
        assert_eq!(round_scale(0.0), 0.0);
    }

    #[test]
    fn json_cannot_close_the_script() {
        let s = script_json(&json!({"label": "</script><b>"}));
        assert!(!s.contains("</"));
        assert_eq!(serde_json::from_str::<Value>(&s).unwrap()["label"], "</script><b>");
    }
}
