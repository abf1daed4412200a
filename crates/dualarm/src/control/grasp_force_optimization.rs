//! Grasp-force optimisation for two flat pads (docs/model.md, *Optimal squeeze*):
//! the internal wrench of least squeeze that puts both pads' wrenches inside
//! their wrench cones.
//!
//! **Variables.** Contact i's wrench on the object is `(f_i, λ_i, μ_i)` (the
//! paper's normal force, tangential force and moment, eq. 4 with moments). The
//! internal wrenches — those the grasp map with contact moments sends to zero
//! resultant — form a 3-dimensional space, `y = (s, t, m)`:
//!
//! ```text
//! pad 1:  (f, λ, μ) += (s,  t,  m)
//! pad 2:  (f, λ, μ) += (s, −t, −m − L t + ΔY s)        L = face-to-face width, ΔY = Y_1 − Y_2
//! ```
//!
//! (forces equal and opposite; the moment about the object's centre,
//! `−ΔY s + L t + μ_1 + μ_2`, zero). s is the squeeze: both normal forces rise by s.
//!
//! **Problem.** With the predicted wrenches `p_i = (a_i, b_i, c_i)`, the cone
//! slopes `k_λ = (1 − ρ) μ`, `k_w = (1 − ρ) w` (ρ the margin, μ the friction
//! coefficient, w the pads' half-width), `F_i = a_i + s`, and a violation v ≥ 0 (N):
//!
//! ```text
//! minimise v, then s, subject to
//!   |b_1 + t|                ≤ k_λ F_1 + v          |c_1 + m|                       ≤ k_w F_1 + w v
//!   |b_2 − t|                ≤ k_λ F_2 + v          |c_2 + ΔY s − L t − m|          ≤ k_w F_2 + w v
//!   F_i ≥ f_min − v,  F_i ≤ f_max + v  (i = 1, 2),  v ≥ 0
//! ```
//!
//! a linear programme in (s, t, m, v). v = 0 is a wrench inside both shrunk
//! cones (feasible). Otherwise v is the least largest violation, in newtons
//! (a moment's violation divided by w: the force at the pad's edge it stands for).
//!
//! **Exact solution by elimination.** m enters only the two moment rows; they
//! admit an m iff `|c_1 + c_2 + ΔY s − L t| ≤ k_w (F_1 + F_2) + 2 w v` (two
//! intervals of m intersect iff their centres are no farther apart than the sum
//! of their radii). Then t has three lower bounds `l_j(s, v)` and three upper
//! bounds `u_k(s, v)` (two friction rows and this moment row), all linear, and
//! a t exists iff `l_j ≤ u_k` for all nine pairs (Fourier–Motzkin). With the
//! normal-force rows this leaves at most 13 half-planes `α s + γ v ≥ β` with
//! γ > 0, i.e. `v ≥ B − A s` (B = β/γ, A = α/γ). The least v is
//! `v* = max(0, max over constant lines B, max over pairs of a falling line
//! (A_j > 0) and a rising one (A_k < 0) of their crossing (A_j B_k − A_k B_j)/(A_j − A_k))`:
//! a minimum of a maximum of lines in one variable is set by one constant line
//! or by one falling and one rising line. The least s at v* is the largest of
//! `(B_j − v*)/A_j` over the falling lines (the lower normal-force bound is
//! always one, so s is bounded below). t is then the centre of its interval
//! `[max l_j, min u_k]` and m the centre of its interval: among the least
//! squeezes, the one farthest from the cones' edges in those two directions.
//!
//! Without `f_max` and with `|ΔY| < k_λ L + 2 k_w` (the pads face each other
//! squarely enough), every line falls and v* = 0: squeezing harder always
//! helps. Infeasibility comes from `f_max`, from μ = 0 with a tangential load,
//! or from offsets so large that squeezing turns the pads' wrenches.
//!
//! No allocation, no iteration: about 13 lines and, only when some line rises,
//! their pairs.

use crate::plant::ContactWrench;

/// The constants of one grasp-force problem.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PadCones {
    /// k_λ = (1 − ρ) μ: the shrunk friction-cone slope, |λ| ≤ k_λ f.
    pub friction_slope: f64,
    /// k_w = (1 − ρ) w: the shrunk moment-limit slope, |μ| ≤ k_w f, m.
    pub moment_slope: f64,
    /// w, the pads' half-width, m: scales a moment violation to newtons.
    pub half_width: f64,
    /// L, the object's face-to-face width, m (> 0).
    pub width: f64,
    /// ΔY = Y_1 − Y_2, m.
    pub offset_difference: f64,
    /// f_min, the least normal force of each pad, N.
    pub min_normal_force: f64,
    /// f_max, the largest normal force of each pad, N (∞: none).
    pub max_normal_force: f64,
}

/// The solution: the internal wrench and how far it is from feasible.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct InternalWrench {
    /// s, the squeeze added to both normal forces, N.
    pub squeeze: f64,
    /// t, added to λ_1 and taken from λ_2, N.
    pub tangential: f64,
    /// m, added to μ_1, N m (μ_2 gets `−m − L t + ΔY s`).
    pub moment: f64,
    /// v*, the least largest violation of the cones and normal-force bounds, N (0: feasible).
    pub violation: f64,
}

impl InternalWrench {
    /// Whether no internal wrench satisfies every constraint (v* > 0).
    pub fn infeasible(&self) -> bool {
        self.violation > 0.0
    }

    /// The internal wrench on each pad, `(f, λ, μ)`, for cones `c`.
    pub fn wrenches(&self, c: &PadCones) -> [ContactWrench; 2] {
        let (s, t, m) = (self.squeeze, self.tangential, self.moment);
        [ContactWrench { f: s, lambda: t, n: m }, ContactWrench { f: s, lambda: -t, n: -m - c.width * t + c.offset_difference * s }]
    }
}

/// One half-plane `v ≥ b − a s`.
#[derive(Debug, Clone, Copy)]
struct Line {
    a: f64,
    b: f64,
}

/// A bound on t: `p + q s + r v`.
#[derive(Debug, Clone, Copy)]
struct Affine {
    p: f64,
    q: f64,
    r: f64,
}

impl Affine {
    fn at(&self, s: f64, v: f64) -> f64 {
        self.p + self.q * s + self.r * v
    }
}

/// The three lower and three upper bounds on t, as functions of (s, v).
fn t_bounds(p: &[ContactWrench; 2], c: &PadCones) -> ([Affine; 3], [Affine; 3]) {
    let (kl, kw, w, l, dy) = (c.friction_slope, c.moment_slope, c.half_width, c.width, c.offset_difference);
    let (a1, b1, a2, b2) = (p[0].f, p[0].lambda, p[1].f, p[1].lambda);
    let cc = p[0].n + p[1].n;
    // |C + ΔY s − L t| ≤ k_w (a1 + a2 + 2s) + 2 w v  ⇔  t ∈ [(C + ΔY s − R)/L, (C + ΔY s + R)/L]
    let centre = Affine { p: cc / l, q: dy / l, r: 0.0 };
    let radius = Affine { p: kw * (a1 + a2) / l, q: 2.0 * kw / l, r: 2.0 * w / l };
    let lower = [
        Affine { p: -b1 - kl * a1, q: -kl, r: -1.0 },
        Affine { p: b2 - kl * a2, q: -kl, r: -1.0 },
        Affine { p: centre.p - radius.p, q: centre.q - radius.q, r: -radius.r },
    ];
    let upper = [
        Affine { p: -b1 + kl * a1, q: kl, r: 1.0 },
        Affine { p: b2 + kl * a2, q: kl, r: 1.0 },
        Affine { p: centre.p + radius.p, q: centre.q + radius.q, r: radius.r },
    ];
    (lower, upper)
}

/// The at most 13 half-planes in (s, v), written into `out`; returns how many.
fn lines(p: &[ContactWrench; 2], c: &PadCones, out: &mut [Line; 13]) -> usize {
    let (lower, upper) = t_bounds(p, c);
    let mut n = 0;
    let mut push = |alpha: f64, gamma: f64, beta: f64| {
        // α s + γ v ≥ β, γ > 0  ⇔  v ≥ β/γ − (α/γ) s
        out[n] = Line { a: alpha / gamma, b: beta / gamma };
        n += 1;
    };
    for lo in &lower {
        for up in &upper {
            // lo ≤ up  ⇔  (q_u − q_l) s + (r_u − r_l) v ≥ p_l − p_u
            push(up.q - lo.q, up.r - lo.r, lo.p - up.p);
        }
    }
    for pad in p {
        // a_i + s ≥ f_min − v
        push(1.0, 1.0, c.min_normal_force - pad.f);
        if c.max_normal_force.is_finite() {
            // a_i + s ≤ f_max + v
            push(-1.0, 1.0, pad.f - c.max_normal_force);
        }
    }
    n
}

/// The internal wrench of least squeeze that keeps both pads' wrenches
/// `predicted + internal` inside their shrunk wrench cones and normal-force
/// bounds, or, when none does, the least-violating one (module docs).
pub fn optimal_internal_wrench(predicted: &[ContactWrench; 2], c: &PadCones) -> InternalWrench {
    let mut buf = [Line { a: 0.0, b: 0.0 }; 13];
    let n = lines(predicted, c, &mut buf);
    let lines = &buf[..n];
    // v* = max(0, constant lines, crossings of a falling and a rising line)
    let mut v: f64 = 0.0;
    for j in lines {
        if j.a == 0.0 {
            v = v.max(j.b);
        } else if j.a > 0.0 {
            for k in lines.iter().filter(|k| k.a < 0.0) {
                v = v.max((j.a * k.b - k.a * j.b) / (j.a - k.a));
            }
        }
    }
    // the least s with every falling line at or below v*
    let mut s = f64::NEG_INFINITY;
    for j in lines.iter().filter(|j| j.a > 0.0) {
        s = s.max((j.b - v) / j.a);
    }
    let (lower, upper) = t_bounds(predicted, c);
    let t_lo = lower.iter().fold(f64::NEG_INFINITY, |acc, b| acc.max(b.at(s, v)));
    let t_hi = upper.iter().fold(f64::INFINITY, |acc, b| acc.min(b.at(s, v)));
    let t = 0.5 * (t_lo + t_hi);
    // m ∈ [−c_1 − R_1, −c_1 + R_1] ∩ [D − R_2, D + R_2]
    let (kw, w) = (c.moment_slope, c.half_width);
    let r1 = kw * (predicted[0].f + s) + w * v;
    let r2 = kw * (predicted[1].f + s) + w * v;
    let d = predicted[1].n + c.offset_difference * s - c.width * t;
    let m_lo = (-predicted[0].n - r1).max(d - r2);
    let m_hi = (-predicted[0].n + r1).min(d + r2);
    InternalWrench { squeeze: s, tangential: t, moment: 0.5 * (m_lo + m_hi), violation: v }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cones() -> PadCones {
        PadCones {
            friction_slope: 0.8,
            moment_slope: 0.04,
            half_width: 0.05,
            width: 0.3,
            offset_difference: 0.0,
            min_normal_force: 10.0,
            max_normal_force: f64::INFINITY,
        }
    }

    fn inside(p: &[ContactWrench; 2], y: &InternalWrench, c: &PadCones, tol: f64) -> bool {
        let add = y.wrenches(c);
        (0..2).all(|i| {
            let (f, l, m) = (p[i].f + add[i].f, p[i].lambda + add[i].lambda, p[i].n + add[i].n);
            l.abs() <= c.friction_slope * f + y.violation + tol
                && m.abs() <= c.moment_slope * f + c.half_width * y.violation + tol
                && f >= c.min_normal_force - y.violation - tol
                && f <= c.max_normal_force + y.violation + tol
        })
    }

    #[test]
    fn the_weight_alone_needs_the_friction_squeeze() {
        // each pad carries half of a 9.8 N weight tangentially and nothing else:
        // the least normal force is 4.9 / 0.8, or f_min if larger
        let p = [ContactWrench { f: 0.0, lambda: -4.9, n: 0.0 }, ContactWrench { f: 0.0, lambda: -4.9, n: 0.0 }];
        let mut c = cones();
        c.min_normal_force = 0.0;
        let y = optimal_internal_wrench(&p, &c);
        assert!(!y.infeasible());
        assert!((y.squeeze - 4.9 / 0.8).abs() < 1e-12, "{y:?}");
        assert!(inside(&p, &y, &c, 1e-9));
        c.min_normal_force = 10.0;
        assert!((optimal_internal_wrench(&p, &c).squeeze - 10.0).abs() < 1e-12);
    }

    #[test]
    fn a_moment_is_shared_between_the_pads() {
        // 2 N m on pad 1 only: the internal wrench shares it between the pads'
        // moments (k_w F each) and a couple of tangential forces ±t across the
        // width L (|t| ≤ k_λ F): 2 = (2 k_w + L k_λ) F, F = 2 / 0.32 = 6.25 N,
        // against 50 N for pad 1 alone
        let p = [ContactWrench { f: 0.0, lambda: 0.0, n: 2.0 }, ContactWrench::default()];
        let mut c = cones();
        c.min_normal_force = 0.0;
        let y = optimal_internal_wrench(&p, &c);
        assert!((y.squeeze - 6.25).abs() < 1e-9, "{y:?}");
        assert!((y.tangential - 5.0).abs() < 1e-9, "{y:?}");
        assert!(inside(&p, &y, &c, 1e-9));
    }

    #[test]
    fn a_force_cap_makes_it_infeasible_and_the_least_violating_wrench_is_returned() {
        let p = [ContactWrench { f: 0.0, lambda: -40.0, n: 0.0 }, ContactWrench { f: 0.0, lambda: -40.0, n: 0.0 }];
        let mut c = cones();
        c.max_normal_force = 30.0;
        let y = optimal_internal_wrench(&p, &c);
        // |λ| = 40 ≤ 0.8 F + v with F ≤ 30 + v: v = (40 − 24)/1.8
        assert!(y.infeasible());
        assert!((y.violation - 16.0 / 1.8).abs() < 1e-9, "{y:?}");
        assert!(inside(&p, &y, &c, 1e-9));
    }
}
