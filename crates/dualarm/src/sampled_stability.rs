//! The stability bound of the sampled loop (docs/digital-control.md#why-about-175-hz):
//! eq. (19) at a control period T under zero-order hold, linearised about a
//! pose of the path, and the lowest rate at which it is stable.
//!
//! In object coordinates the plant is `H z̈ = Aᵀτ − n(z, ż)` with H the
//! plant's z-space inertia `H_z + Σ A_iᵀ H_i A_i`. The controller's feedback
//! in the same coordinates is a force `f = D ė + P e + f_I`
//! ([`crate::control::discretization::feedback_matrices`]):
//!
//! ```text
//! D = M_f Λ + K + diag(M̂γ_x, M̂γ_y, Ĵγ_θ),   P = K Λ,   K = Aᵀ K_s A,
//! ḟ_I = I_d ė + I_p e:   the network, Γ ‖h(0)‖² Aᵀ A s,
//!                        and the object model, Γ₀_M Y₀Y₀ᵀ (ė + γ e), Y₀ = (0, g, 0) at rest
//! ```
//!
//! (M_f the inertia f0 multiplies Λė by: the nominal arms', plus the nominal
//! object's in the paper variant). Held over a period, the acceleration of the
//! error is constant, `ë = −H⁻¹ f_k`, so with x = (e, ė, f_I)
//!
//! ```text
//! e_{k+1} = e_k + T ė_k − T²/2 H⁻¹ f_k,   ė_{k+1} = ė_k − T H⁻¹ f_k,   f_I,k+1 = f_I,k + T (I_d ė_k + I_p e_k)
//! ```
//!
//! and a measurement delayed by D samples feeds `x_{k−D}` into f_k. The
//! loop is stable at T while the spectral radius of this map is below 1.
//! On one axis with f = d ė + p e (no integral, no delay) the Jury test gives
//! `T < min(2/λ, 2λ/p)` with λ = d/h, i.e. a critical rate of `λ/2`:
//! `λ = Λ h_c/h + k/h + M̂γ/h` — the Λ/2 of the paper's Λ, scaled by the
//! ratio of the controller's inertia to the plant's (1/1.3 under the 30 %
//! deviation), plus the K_s feedback through the grasp's inertia and the
//! object model's γ. The matrix map here keeps the coupling of the axes,
//! the e-terms, the integral loops and the delay. Terms it leaves out: the
//! velocity-dependent ones (Coriolis, ż_d), the network's gain away from
//! x = 0, and the nonlinearity of the plant between samples.

use nalgebra::{DMatrix, Matrix3, Vector2, Vector3};

use crate::control::discretization::{arms_inertia, feedback_matrices, Discretization};
use crate::control::nominal::Variant;
use crate::control::rbf::RbfNetwork;
use crate::control::Gains;
use crate::model::{DualArm, GraspKinematics};

/// The linearised sampled loop at one pose (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct SampledLoopModel {
    /// H, the plant's z-space inertia.
    pub h: Matrix3<f64>,
    /// M_c, the controller's model of H (used by the implicit design).
    pub m_c: Matrix3<f64>,
    /// D, the feedback on ė.
    pub d: Matrix3<f64>,
    /// P, the feedback on e.
    pub p: Matrix3<f64>,
    /// I_d, the integral loops' rate on ė.
    pub i_d: Matrix3<f64>,
    /// I_p, the integral loops' rate on e.
    pub i_p: Matrix3<f64>,
    /// Samples of measurement delay.
    pub delay: usize,
    /// The discretisation.
    pub design: Discretization,
}

/// What eq. (19) holds: the network (its shape and Γ) and the object model.
#[derive(Debug, Clone, Copy)]
pub struct LoopParts<'a> {
    /// The network, None without one.
    pub network: Option<&'a RbfNetwork>,
    /// σ̂₀ of the object model, None without one.
    pub sigma_hat: Option<Vector2<f64>>,
}

impl SampledLoopModel {
    /// The loop at `kin` (a pose of the plant `plant`), for the controller's
    /// nominal model `nominal`, gains, variant and parts.
    pub fn at(
        plant: &DualArm,
        nominal: &DualArm,
        kin: &GraspKinematics,
        gains: &Gains,
        variant: Variant,
        parts: LoopParts<'_>,
        delay: usize,
        design: Discretization,
    ) -> Self {
        let h = arms_inertia(plant, kin) + plant.object.mass_matrix();
        let (d, p, m_c) = feedback_matrices(nominal, kin, gains, variant, parts.sigma_hat);
        let lambda = Matrix3::from_diagonal(&gains.lambda);
        let mut i_d = Matrix3::zeros();
        let mut i_p = Matrix3::zeros();
        if let Some(net) = parts.network {
            let mut act = vec![0.0; net.nodes()];
            net.activations(&nalgebra::Vector6::zeros(), &mut act);
            let h2: f64 = act.iter().map(|a| a * a).sum();
            let ata = kin.a[0].transpose() * kin.a[0] + kin.a[1].transpose() * kin.a[1];
            i_d += ata * (net.rate() * h2);
            i_p += ata * (net.rate() * h2) * lambda;
        }
        if parts.sigma_hat.is_some() {
            // Ṁ̂ = −Γ₀ (ÿ_r + g) s₀_y at rest: F_y^d = M̂ g gains Γ₀ g² (ė_y + γ_y e_y)
            let g = nominal.object.gravity();
            let k = gains.gamma0.x * g * g;
            i_d[(1, 1)] += k;
            i_p[(1, 1)] += k * gains.gamma.y;
        }
        Self { h, m_c, d, p, i_d, i_p, delay, design }
    }

    /// The one-period map of `x = (e, ė, f_I, delayed (e, ė)…)` at period `t`.
    pub fn transition(&self, t: f64) -> DMatrix<f64> {
        let n = 9 + 6 * self.delay;
        let mut m = DMatrix::<f64>::zeros(n, n);
        let h_inv = self.h.try_inverse().unwrap_or_else(Matrix3::zeros);
        // the force at step k from the (possibly delayed) errors: f = F_e e + F_v ė + f_I
        let (f_e, f_v) = match self.design {
            Discretization::Euler => (self.p, self.d),
            Discretization::Implicit => {
                let l = self.m_c + self.d * t + self.p * (0.5 * t * t);
                let li = l.try_inverse().unwrap_or_else(Matrix3::zeros);
                (self.m_c * li * self.p, self.m_c * li * (self.d + self.p * t))
            }
        };
        // columns of the errors the controller reads: the current or the oldest delayed copy
        let (ce, cv) = if self.delay == 0 { (0, 3) } else { (9 + 6 * (self.delay - 1), 9 + 6 * (self.delay - 1) + 3) };
        let set = |m: &mut DMatrix<f64>, r: usize, c: usize, b: &Matrix3<f64>| {
            for i in 0..3 {
                for j in 0..3 {
                    m[(r + i, c + j)] += b[(i, j)];
                }
            }
        };
        let id = Matrix3::identity();
        let acc_e = -h_inv * f_e;
        let acc_v = -h_inv * f_v;
        let acc_f = -h_inv;
        // e
        set(&mut m, 0, 0, &id);
        set(&mut m, 0, 3, &(id * t));
        set(&mut m, 0, ce, &(acc_e * (0.5 * t * t)));
        set(&mut m, 0, cv, &(acc_v * (0.5 * t * t)));
        set(&mut m, 0, 6, &(acc_f * (0.5 * t * t)));
        // ė
        set(&mut m, 3, 3, &id);
        set(&mut m, 3, ce, &(acc_e * t));
        set(&mut m, 3, cv, &(acc_v * t));
        set(&mut m, 3, 6, &(acc_f * t));
        // f_I
        set(&mut m, 6, 6, &id);
        set(&mut m, 6, ce, &(self.i_p * t));
        set(&mut m, 6, cv, &(self.i_d * t));
        // the delay line: copy 1 ← (e, ė), copy j ← copy j − 1
        for j in 0..self.delay {
            let (r, c) = (9 + 6 * j, if j == 0 { 0 } else { 9 + 6 * (j - 1) });
            for i in 0..6 {
                m[(r + i, c + i)] = 1.0;
            }
        }
        m
    }

    /// The spectral radius of [`SampledLoopModel::transition`] at period `t`
    /// ([`spectral_radius`]).
    pub fn spectral_radius(&self, t: f64) -> f64 {
        spectral_radius(self.transition(t))
    }

    /// The shortest period at which the loop is unstable (spectral radius
    /// above 1 + 1e-9: an integral state that nothing feeds, such as the
    /// object model's on x and θ, keeps an eigenvalue of exactly 1),
    /// found by stepping the period up from `t_min` by 1 % and bisecting the
    /// first crossing to 1e-4 relative; None if it is stable up to `t_max`.
    pub fn critical_period(&self, t_min: f64, t_max: f64) -> Option<f64> {
        let unstable = |t: f64| self.spectral_radius(t) > 1.0 + 1e-9;
        let mut lo = t_min;
        if unstable(lo) {
            return Some(lo);
        }
        while lo < t_max {
            let hi = (lo * 1.01).min(t_max);
            if unstable(hi) {
                let (mut a, mut b) = (lo, hi);
                while (b - a) > 1e-4 * a {
                    let mid = 0.5 * (a + b);
                    if unstable(mid) {
                        b = mid;
                    } else {
                        a = mid;
                    }
                }
                return Some(b);
            }
            lo = hi;
        }
        None
    }
}

/// The spectral radius ρ(Φ) = lim ‖Φᵏ‖^(1/k) (Gelfand's formula) by 60
/// repeated squarings with renormalisation, `log ρ ≈ log ‖Φ^(2^j)‖ / 2^j`:
/// no eigenvalue iteration to fail on repeated or defective eigenvalues (a
/// Jordan block of size m adds (m − 1) log k / k to log ρ, k = 2^60).
pub fn spectral_radius(phi: DMatrix<f64>) -> f64 {
    let mut b = phi;
    let mut log_scale = 0.0;
    let mut weight = 1.0;
    for _ in 0..60 {
        let n = b.norm();
        if n == 0.0 || !n.is_finite() {
            return if n == 0.0 { 0.0 } else { f64::INFINITY };
        }
        b /= n;
        log_scale += weight * n.ln();
        b = &b * &b;
        weight *= 0.5;
    }
    // the last square's norm completes the product
    let n = b.norm();
    if n == 0.0 {
        return 0.0;
    }
    (log_scale + weight * n.ln()).exp()
}

/// The critical rate along a path: the lowest rate, Hz, at which the loop
/// linearised at every sampled pose of the path is stable, and the time of
/// the pose that sets it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CriticalRate {
    /// Hz (0 when stable down to the slowest rate tried).
    pub rate: f64,
    /// The time on the path whose pose needs it, s.
    pub at: f64,
}

/// The critical rate of experiment `ex`'s controller (eq. 19 and its
/// reductions, computed torque) along its path, over `poses` evenly spaced
/// poses of [0, sim.duration], with `delay` samples of measurement delay and
/// the discretisation `design`. None for a controller the model does not cover (passive).
pub fn critical_rate(ex: &crate::Experiment, poses: usize, delay: usize, design: Discretization) -> Option<CriticalRate> {
    use crate::scenario::ControllerKind as K;
    let sc = &ex.scenario;
    let kind = sc.controller.kind;
    let gains = sc.gains().ok()?;
    let network = match &ex.system.controller {
        crate::experiment::AnyController::Adaptive(c) if kind == K::Paper => c.network().cloned(),
        _ => None,
    };
    let sigma = Vector2::new(ex.nominal.object.mass(), ex.nominal.object.inertia());
    let (nominal, variant, sigma_hat) = match kind {
        K::Paper | K::PaperNoNn => (&ex.nominal, sc.controller.variant, Some(sigma)),
        K::Eq14 => (&ex.nominal, sc.controller.variant, None),
        // exact model, f0 as the paper's variant, no object model
        K::ComputedTorque => (&ex.model, Variant::Paper, None),
        K::Passive => return None,
    };
    let parts = LoopParts { network: network.as_ref(), sigma_hat };
    let mut worst = CriticalRate { rate: 0.0, at: 0.0 };
    let duration = sc.sim.duration;
    for k in 0..poses.max(1) {
        let t = duration * k as f64 / (poses.max(2) - 1) as f64;
        let z = ex.system.trajectory.at(t).z;
        let q = ex.model.joint_angles(&z).ok()?;
        let kin = GraspKinematics::new(&ex.model, &z, &Vector3::zeros(), q, 0.0).ok()?;
        let m = SampledLoopModel::at(&ex.model, nominal, &kin, &gains, variant, parts, delay, design);
        if let Some(period) = m.critical_period(1e-5, 1.0) {
            let rate = 1.0 / period;
            if rate > worst.rate {
                worst = CriticalRate { rate, at: t };
            }
        }
    }
    Some(worst)
}

/// Whether the scenario `sc` tracks at `controller.rate = rate` Hz, as
/// docs/digital-control.md defines it: the run completes with each of
/// max |e_x|, max |e_y|, max |e_θ| within 2× those of `continuous`, the
/// summary of the same scenario run in continuous time (without its sensors).
pub fn tracks_at(sc: &crate::Scenario, rate: u32, continuous: &crate::Summary) -> Result<bool, crate::BuildError> {
    let mut s = sc.clone();
    s.controller.rate = Some(rate as f64);
    let (run, failed) = summary_of(&s)?;
    Ok(!failed && (0..3).all(|k| run.max_abs_error[k] <= 2.0 * continuous.max_abs_error[k]))
}

/// The measured threshold the bound is checked against: the lowest whole
/// rate in (lo, hi] at which `sc` tracks ([`tracks_at`]), by bisection to
/// 1 Hz; None when the bracket does not hold (`lo` tracks, or `hi` does not).
/// Bisection assumes one crossing in the bracket, as the rate tables of
/// docs/digital-control.md show for every controller.
pub fn measured_threshold(sc: &crate::Scenario, mut lo: u32, mut hi: u32) -> Result<Option<u32>, crate::BuildError> {
    // the continuous-time run of the same scenario: sensors belong to a sampled loop
    let mut continuous = sc.clone();
    continuous.controller.rate = None;
    continuous.sensors = None;
    let (reference, _) = summary_of(&continuous)?;
    if lo >= hi || tracks_at(sc, lo, &reference)? || !tracks_at(sc, hi, &reference)? {
        return Ok(None);
    }
    while hi - lo > 1 {
        let mid = lo + (hi - lo) / 2;
        if tracks_at(sc, mid, &reference)? {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Ok(Some(hi))
}

/// The summary of one run of `sc` (in memory, nothing recorded) and whether it failed.
fn summary_of(sc: &crate::Scenario) -> Result<(crate::Summary, bool), crate::BuildError> {
    let mut ex = sc.build()?;
    let mut s = ex.summary_start();
    let failed = ex.run(&mut s).is_err();
    Ok((s.finish(), failed))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One axis, f = d ė + p e, no integral, no delay: the Jury bound
    /// T* = min(2h/d, 2d/p).
    #[test]
    fn one_axis_matches_the_jury_bound() {
        let (h, d, p) = (2.0, 800.0, 5e4);
        let diag = |v: f64| Matrix3::identity() * v;
        let m = SampledLoopModel {
            h: diag(h),
            m_c: diag(h),
            d: diag(d),
            p: diag(p),
            i_d: Matrix3::zeros(),
            i_p: Matrix3::zeros(),
            delay: 0,
            design: Discretization::Euler,
        };
        let want = (2.0 * h / d).min(2.0 * d / p);
        let got = m.critical_period(1e-5, 1.0).unwrap();
        assert!((got / want - 1.0).abs() < 2e-4, "{got} vs {want}");
        // the implicit design of the same loop with the exact model: stable at every period
        let implicit = SampledLoopModel { design: Discretization::Implicit, ..m.clone() };
        assert!(implicit.critical_period(1e-5, 1.0).is_none());
        // with a delay of one sample the bound is lower
        let delayed = SampledLoopModel { delay: 1, ..m };
        assert!(delayed.critical_period(1e-5, 1.0).unwrap() < 0.7 * got);
    }
}
