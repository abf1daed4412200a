//! Rosenbrock-W methods with an embedded error estimate, in the transformed
//! variables of Hairer & Wanner (*Solving ODEs II*, §IV.7, eq. 7.4'), for a
//! [`LinearlyImplicit`] system: with J the system's approximation of the
//! stiff part of ∂f/∂x and `W = I − γ h J`,
//!
//! ```text
//! W u_i = γ h f(t + α_i h, x + Σ_{j<i} a_ij u_j) + γ Σ_{j<i} c_ij u_j
//! x(t + h) = x + Σ m_i u_i,        error estimate  Σ e_i u_i
//! ```
//!
//! where, from the method's tables (A strictly lower, Γ lower with diagonal γ,
//! weights b and embedded b̂): a = A Γ⁻¹, c_ij = −(Γ⁻¹)_ij, m = bᵀ Γ⁻¹,
//! e = (b − b̂)ᵀ Γ⁻¹, α_i = Σ_j A_ij. A W-method keeps its order for any J, so J
//! may hold only the stiff forces and stay fixed over a step; time enters f
//! only (the non-autonomous correction is not needed: t is a state whose
//! column of J is zero). One factorisation of W and s evaluations per step;
//! preallocated buffers: after [`RosenbrockW::new`] stepping never allocates.
//!
//! **Sub-steps** ([`StepControl`]). A run still advances by whole steps of
//! `dt` and is observed at each `t_k = k ⊗ dt`; inside each the method takes as
//! many sub-steps as its error estimate asks, so that no sub-step's local
//! error exceeds [`TOLERANCE`] in any entry (relative to the system's
//! [`LinearlyImplicit::error_scale`]): short ones where contacts open, close
//! or slide, `dt` itself where the motion is smooth. The sizes come from the
//! usual controller `h ← h · clamp(0.9 ε^(−1/3), 0.2, 5)` (ε the largest
//! scaled error; the embedded solution is of order 2), so a run is as
//! deterministic as a fixed-step one. J is computed afresh after
//! [`JACOBIAN_AGE`] accepted sub-steps or a rejected one, and kept (only
//! factorised again when h changes) in between.

use super::{LinearlyImplicit, Observer, System};
use crate::error::{PoseError, SimError};

/// The largest local error of one sub-step, in units of the system's error
/// scale: for the plants here 1e-7 m (rad) in the coordinates and bristles and
/// 1e-4 m/s (rad/s) in the rates (`Plant::error_scale`). On the pad plant's
/// reference this keeps the object's pose within 1e-6 m (rad) of RK4 at
/// 1e-5 s at every sample (tests/rosw_accuracy.rs).
pub const TOLERANCE: f64 = 1e-7;

/// Accepted sub-steps a Jacobian is kept for.
pub const JACOBIAN_AGE: usize = 8;

/// The shortest sub-step, s: a step that would need a shorter one fails.
pub const MIN_STEP: f64 = 1e-10;

/// Most stages of a table here.
pub const MAX_STAGES: usize = 4;

/// A Rosenbrock-W method in transformed form (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tableau {
    /// Stages s.
    pub stages: usize,
    /// γ, the diagonal of Γ.
    pub gamma: f64,
    /// a_ij (j < i).
    pub(crate) a: [[f64; MAX_STAGES]; MAX_STAGES],
    /// c_ij (j < i).
    pub(crate) c: [[f64; MAX_STAGES]; MAX_STAGES],
    /// α_i, the stage times as fractions of h.
    pub(crate) alpha: [f64; MAX_STAGES],
    /// m_i.
    pub(crate) m: [f64; MAX_STAGES],
    /// e_i (zero without an embedded method).
    pub(crate) e: [f64; MAX_STAGES],
    /// Order of the method and of its embedded one.
    pub order: (u32, u32),
}

impl Tableau {
    /// The transformed tables of the method with propagation table `big_a`
    /// (strictly lower), stage table `big_gamma` (lower, diagonal γ), weights
    /// `b` and embedded weights `b_hat`, of orders `order`.
    pub fn new(big_a: &[&[f64]], big_gamma: &[&[f64]], b: &[f64], b_hat: &[f64], order: (u32, u32)) -> Self {
        let s = b.len();
        assert!(s <= MAX_STAGES && big_a.len() == s && big_gamma.len() == s && b_hat.len() == s);
        let gamma = big_gamma[0][0];
        // Γ⁻¹ by forward substitution (Γ is lower triangular)
        let mut inv = [[0.0; MAX_STAGES]; MAX_STAGES];
        for col in 0..s {
            for i in 0..s {
                let rhs = if i == col { 1.0 } else { 0.0 };
                let sum: f64 = (0..i).map(|k| big_gamma[i][k] * inv[k][col]).sum();
                inv[i][col] = (rhs - sum) / big_gamma[i][i];
            }
        }
        let mut t = Self {
            stages: s,
            gamma,
            a: [[0.0; MAX_STAGES]; MAX_STAGES],
            c: [[0.0; MAX_STAGES]; MAX_STAGES],
            alpha: [0.0; MAX_STAGES],
            m: [0.0; MAX_STAGES],
            e: [0.0; MAX_STAGES],
            order,
        };
        for i in 0..s {
            t.alpha[i] = big_a[i].iter().sum();
            for j in 0..i {
                t.a[i][j] = (0..s).map(|k| big_a[i][k] * inv[k][j]).sum();
                t.c[i][j] = -inv[i][j];
            }
            t.m[i] = (0..s).map(|k| b[k] * inv[k][i]).sum();
            t.e[i] = (0..s).map(|k| (b[k] - b_hat[k]) * inv[k][i]).sum();
        }
        t
    }

    /// ROS34PW2 of Rang & Angermann (BIT 45, 2005): 4 stages, order 3 as a
    /// W-method (any J), embedded order 2, stiffly accurate and L-stable,
    /// γ = 0.435866521508459; its tables as printed there (17 significant
    /// digits, more than an f64 holds: kept as printed).
    #[allow(clippy::excessive_precision)]
    pub fn ros34pw2() -> Self {
        let g = 4.3586652150845900e-01;
        Self::new(
            &[
                &[0.0, 0.0, 0.0, 0.0],
                &[8.7173304301691801e-01, 0.0, 0.0, 0.0],
                &[8.4457060015369423e-01, -1.1299064236484185e-01, 0.0, 0.0],
                &[0.0, 0.0, 1.0, 0.0],
            ],
            &[
                &[g, 0.0, 0.0, 0.0],
                &[-8.7173304301691801e-01, g, 0.0, 0.0],
                &[-9.0338057013044082e-01, 5.4180672388095326e-02, g, 0.0],
                &[2.4212380706095346e-01, -1.2232505839045147e+00, 5.4526025533510214e-01, g],
            ],
            &[2.4212380706095346e-01, -1.2232505839045147e+00, 1.5452602553351020e+00, g],
            &[3.7810903145819369e-01, -9.6042292212423178e-02, 5.0000000000000000e-01, 2.1793326075422950e-01],
            (3, 2),
        )
    }

    /// ROS2 (Verwer et al. 1999; [`super::rosenbrock::Ros2`]) in this form,
    /// with the first-order embedded solution `x + h k₁`: to check the
    /// transformation against the hand-written method.
    pub fn ros2() -> Self {
        let g = super::rosenbrock::GAMMA;
        Self::new(&[&[0.0, 0.0], &[1.0, 0.0]], &[&[g, 0.0], &[-2.0 * g, g]], &[0.5, 0.5], &[1.0, 0.0], (2, 1))
    }
}

/// The sub-step sizes of an error-controlled run (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepControl {
    /// The sub-step to try next, s.
    h: f64,
    /// The step of the run, s: the longest sub-step.
    dt: f64,
    /// Accepted sub-steps since J was computed.
    age: usize,
    /// Whether the last attempt was rejected.
    rejected: bool,
}

/// What [`StepControl::judge`] decided.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// The sub-step stands.
    Accept,
    /// Try again with the (shorter) [`StepControl::next`] sub-step.
    Retry,
}

impl StepControl {
    /// Sub-steps of at most `dt`, the first `dt`.
    pub fn new(dt: f64) -> Self {
        Self { h: dt, dt, age: usize::MAX, rejected: false }
    }

    /// The next sub-step from `t`, landing exactly on `t_end` (the end of
    /// the run's step): the remaining time when it is at most h (or at most
    /// 1.2 h after an accepted sub-step: a retry never tries the rejected
    /// length again), half of it when it is less than 2h (no sliver at the
    /// end), else h.
    pub fn next(&self, t: f64, t_end: f64) -> f64 {
        let left = t_end - t;
        if left <= self.h || (!self.rejected && left <= 1.2 * self.h) {
            left
        } else if left < 2.0 * self.h {
            0.5 * left
        } else {
            self.h
        }
    }

    /// The sub-step it would try next, s, without the end of a step.
    pub fn h(&self) -> f64 {
        self.h
    }

    /// Whether the next attempt should compute J afresh.
    pub fn fresh_jacobian(&self) -> bool {
        self.rejected || self.age >= JACOBIAN_AGE
    }

    /// Notes that J was computed afresh.
    pub fn jacobian_computed(&mut self) {
        self.age = 0;
    }

    /// Judges an attempted sub-step of `h` (`clipped` when shorter than
    /// [`StepControl::next`] would have been without the end of the step) by
    /// its scaled error `err` (NaN or ∞ for a failed attempt), and sets the
    /// next sub-step. Fails when the next would be shorter than [`MIN_STEP`].
    pub fn judge(&mut self, t: f64, h: f64, clipped: bool, err: f64) -> Result<Verdict, SimError> {
        if err <= 1.0 {
            let fac = (0.9 * err.max(1e-12).powf(-1.0 / 3.0)).clamp(0.2, 5.0);
            self.h = if clipped && fac >= 1.0 { self.h } else { h * fac }.min(self.dt);
            self.age = self.age.saturating_add(1);
            self.rejected = false;
            return Ok(Verdict::Accept);
        }
        let fac = if err.is_finite() { (0.9 * err.powf(-1.0 / 3.0)).clamp(0.2, 0.9) } else { 0.25 };
        self.h = h * fac;
        self.rejected = true;
        if self.h < MIN_STEP {
            return Err(SimError { t, cause: PoseError::NonFinite { what: "error-controlled step (the sub-step fell below 1e-10 s)" } });
        }
        Ok(Verdict::Retry)
    }
}

/// The largest entry of `err` divided by `TOLERANCE × scale` (entries of
/// scale 0 left out); ∞ when one is not finite.
pub fn scaled_error(err: &[f64], scale: &[f64]) -> f64 {
    let mut worst: f64 = 0.0;
    for (e, s) in err.iter().zip(scale) {
        if *s > 0.0 {
            let r = (e / (TOLERANCE * s)).abs();
            if !r.is_finite() {
                return f64::INFINITY;
            }
            worst = worst.max(r);
        }
    }
    worst
}

/// Stage buffers of a [`Tableau`] for a state of fixed length.
#[derive(Debug, Clone)]
pub struct RosenbrockW {
    tableau: Tableau,
    u: [Vec<f64>; MAX_STAGES],
    arg: Vec<f64>,
    /// The first stage's derivative, at the sub-step's start (kept for a retry).
    f0: Vec<f64>,
    f: Vec<f64>,
    err: Vec<f64>,
    scale: Vec<f64>,
    trial: Vec<f64>,
}

impl RosenbrockW {
    /// Buffers for `tableau` and a state of length `dim`.
    pub fn new(tableau: Tableau, dim: usize) -> Self {
        let v = || vec![0.0; dim];
        Self { tableau, u: std::array::from_fn(|_| v()), arg: v(), f0: v(), f: v(), err: v(), scale: v(), trial: v() }
    }

    /// The method.
    pub fn tableau(&self) -> &Tableau {
        &self.tableau
    }

    /// Evaluates the system at `(t, x)` and hands it to `observer` without stepping.
    pub fn observe_at<S: System, O: Observer<S>>(&mut self, system: &mut S, t: f64, x: &[f64], observer: &mut O) -> Result<(), SimError> {
        system.derivative(t, x, &mut self.f0)?;
        observer.observe(t, x, system);
        Ok(())
    }

    /// One step `x(t) → x(t + h)` of fixed size, handing `(t, x)` to
    /// `observer` right after the first evaluation (at the step's start), with
    /// J computed afresh; `err`, when given, receives the embedded error estimate.
    pub fn step_observed<S: LinearlyImplicit, O: Observer<S>>(
        &mut self,
        system: &mut S,
        t: f64,
        x: &mut [f64],
        h: f64,
        observer: &mut O,
        err: Option<&mut [f64]>,
    ) -> Result<(), SimError> {
        system.derivative(t, x, &mut self.f0)?;
        observer.observe(t, x, system);
        system.prepare_implicit(t, x, self.tableau.gamma * h)?;
        self.stages(system, t, x, h)?;
        if let Some(err) = err {
            err.copy_from_slice(&self.err);
        }
        x.copy_from_slice(&self.trial);
        Ok(())
    }

    /// The stages of a sub-step of `h` from `(t, x)`, whose first derivative is
    /// in `f0` and whose W is factorised: the new state into `trial`, the error
    /// estimate into `err`.
    fn stages<S: LinearlyImplicit>(&mut self, system: &mut S, t: f64, x: &[f64], h: f64) -> Result<(), SimError> {
        let tb = self.tableau;
        let gh = tb.gamma * h;
        for i in 0..tb.stages {
            if i > 0 {
                // the stage argument x + Σ a_ij u_j
                self.arg.copy_from_slice(x);
                for j in 0..i {
                    let a = tb.a[i][j];
                    if a != 0.0 {
                        for (o, u) in self.arg.iter_mut().zip(&self.u[j]) {
                            *o += a * u;
                        }
                    }
                }
                system.derivative(t + tb.alpha[i] * h, &self.arg, &mut self.f)?;
            }
            let f = if i == 0 { &self.f0 } else { &self.f };
            let (done, rest) = self.u.split_at_mut(i);
            let ui = &mut rest[0];
            for (o, f) in ui.iter_mut().zip(f) {
                *o = gh * f;
            }
            for (j, uj) in done.iter().enumerate() {
                let c = tb.gamma * tb.c[i][j];
                for (o, u) in ui.iter_mut().zip(uj) {
                    *o += c * u;
                }
            }
            system.solve_implicit(ui);
        }
        self.trial.copy_from_slice(x);
        self.err.fill(0.0);
        for i in 0..tb.stages {
            let (m, e) = (tb.m[i], tb.e[i]);
            for ((o, r), u) in self.trial.iter_mut().zip(self.err.iter_mut()).zip(&self.u[i]) {
                *o += m * u;
                *r += e * u;
            }
        }
        Ok(())
    }

    /// Advances `x` from `t` to `t_end` in error-controlled sub-steps (module
    /// docs), handing `(t, x)` to `observer` after the first evaluation.
    pub fn advance<S: LinearlyImplicit, O: Observer<S>>(
        &mut self,
        system: &mut S,
        control: &mut StepControl,
        t: f64,
        t_end: f64,
        x: &mut [f64],
        observer: &mut O,
    ) -> Result<(), SimError> {
        system.error_scale(&mut self.scale);
        let mut now = t;
        let mut first = true;
        while now < t_end {
            system.derivative(now, x, &mut self.f0)?;
            if first {
                observer.observe(now, x, system);
                first = false;
            }
            loop {
                let h = control.next(now, t_end);
                let g = self.tableau.gamma * h;
                if control.fresh_jacobian() || !system.refactorise(g)? {
                    system.prepare_implicit(now, x, g)?;
                    control.jacobian_computed();
                }
                let err = match self.stages(system, now, x, h) {
                    Ok(()) => scaled_error(&self.err, &self.scale),
                    Err(_) => f64::INFINITY,
                };
                let clipped = h < control.h();
                match control.judge(now, h, clipped, err)? {
                    Verdict::Accept => {
                        x.copy_from_slice(&self.trial);
                        now = if t_end - now <= h * (1.0 + 1e-12) { t_end } else { now + h };
                        break;
                    }
                    Verdict::Retry => {}
                }
            }
        }
        Ok(())
    }

    /// Integrates `system` from `x` at `t0` over `steps` steps of `dt`, each
    /// in error-controlled sub-steps, observed at `t_k = t0 + k dt` and at
    /// the end (as [`super::simulate`]). On a failure `x` holds the last
    /// accepted sub-step.
    pub fn simulate<S: LinearlyImplicit, O: Observer<S>>(
        &mut self,
        system: &mut S,
        x: &mut [f64],
        t0: f64,
        dt: f64,
        steps: usize,
        observer: &mut O,
    ) -> Result<(), SimError> {
        super::check_state_length(system, x, t0)?;
        let mut control = StepControl::new(dt);
        for k in 0..steps {
            self.advance(system, &mut control, t0 + k as f64 * dt, t0 + (k + 1) as f64 * dt, x, observer)?;
        }
        self.observe_at(system, t0 + steps as f64 * dt, x, observer)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `ẋ = λ x` with J = λ exactly (or J = 0: the method must keep its order anyway).
    struct Linear {
        lambda: f64,
        jac: f64,
        g: f64,
    }
    impl System for Linear {
        fn dim(&self) -> usize {
            1
        }
        fn derivative(&mut self, t: f64, x: &[f64], dxdt: &mut [f64]) -> Result<(), SimError> {
            // non-autonomous on purpose: ẋ = λ x + cos t
            dxdt[0] = self.lambda * x[0] + t.cos();
            Ok(())
        }
    }
    impl LinearlyImplicit for Linear {
        fn prepare_implicit(&mut self, _t: f64, _x: &[f64], g: f64) -> Result<(), SimError> {
            self.g = g;
            Ok(())
        }
        fn solve_implicit(&self, f: &mut [f64]) {
            f[0] /= 1.0 - self.g * self.jac;
        }
    }

    fn error_at_one(tb: Tableau, lambda: f64, jac: f64, n: usize) -> f64 {
        let mut sys = Linear { lambda, jac, g: 0.0 };
        let mut m = RosenbrockW::new(tb, 1);
        let mut x = [1.0];
        let h = 1.0 / n as f64;
        for k in 0..n {
            m.step_observed(&mut sys, k as f64 * h, &mut x, h, &mut (), None).unwrap();
        }
        // x' = λx + cos t, x(0) = 1
        let exact = {
            let (l, t) = (lambda, 1.0f64);
            let p = (l * l + 1.0).recip();
            let part = |t: f64| p * (t.sin() - l * t.cos());
            (1.0 - part(0.0)) * (l * t).exp() + part(t)
        };
        (x[0] - exact).abs()
    }

    #[test]
    fn ros34pw2_is_third_order_for_any_jacobian() {
        for jac in [-2.0, 0.0, 3.0] {
            let e1 = error_at_one(Tableau::ros34pw2(), -2.0, jac, 40);
            let e2 = error_at_one(Tableau::ros34pw2(), -2.0, jac, 80);
            let rate = (e1 / e2).log2();
            assert!((2.7..3.4).contains(&rate), "J = {jac}: rate {rate} ({e1:e} → {e2:e})");
        }
    }

    #[test]
    fn a_retry_at_the_end_of_a_step_never_tries_the_rejected_length_again() {
        // found on the pad plant: the remaining 6.8e-5 s was stretched to (≤ 1.2 h),
        // rejected, and offered again after h shrank to 6.1e-5 s, forever
        let mut c = StepControl::new(1e-3);
        c.h = 6.0e-5;
        c.rejected = false;
        let (t, t_end) = (0.0, 6.8e-5);
        let h = c.next(t, t_end);
        assert_eq!(h, t_end - t);
        assert_eq!(c.judge(t, h, false, 1.0056).unwrap(), Verdict::Retry);
        let retry = c.next(t, t_end);
        assert!(retry < h, "{retry:e} after a rejected {h:e}");
        // and sub-steps still land exactly on the end of the step
        assert_eq!(c.judge(t, retry, false, 0.5).unwrap(), Verdict::Accept);
        assert_eq!(c.next(t + retry, t_end), t_end - (t + retry));
    }

    #[test]
    fn ros34pw2_damps_a_stiff_mode_in_one_step() {
        // L-stable: with J exact the stability function R(z) → 0 as z = λh → −∞,
        // as 1/z (R(z) ≈ −2.9/z here), so one step leaves 1/|z| of a stiff mode
        let after_one_step = |lambda: f64| {
            let mut sys = Linear { lambda, jac: lambda, g: 0.0 };
            let mut m = RosenbrockW::new(Tableau::ros34pw2(), 1);
            let mut x = [1.0];
            m.step_observed(&mut sys, 0.0, &mut x, 1e-3, &mut (), None).unwrap();
            x[0]
        };
        let (a, b) = (after_one_step(-1e8), after_one_step(-1e10));
        assert!(a.abs() < 1e-4 && b.abs() < 1e-6, "{a:e}, {b:e}");
        let ratio = a / b;
        assert!((50.0..200.0).contains(&ratio), "R(z) falls as 1/z: {a:e} / {b:e} = {ratio}");
    }

    #[test]
    fn the_table_of_ros2_steps_as_the_hand_written_ros2() {
        let mut a = Linear { lambda: -30.0, jac: -25.0, g: 0.0 };
        let mut b = Linear { lambda: -30.0, jac: -25.0, g: 0.0 };
        let mut w = RosenbrockW::new(Tableau::ros2(), 1);
        let mut r = super::super::rosenbrock::Ros2::new(1);
        let (mut xa, mut xb) = ([1.0], [1.0]);
        for k in 0..20 {
            w.step_observed(&mut a, k as f64 * 0.01, &mut xa, 0.01, &mut (), None).unwrap();
            r.step(&mut b, k as f64 * 0.01, &mut xb, 0.01).unwrap();
        }
        assert!((xa[0] - xb[0]).abs() < 1e-14 * xb[0].abs().max(1.0), "{} vs {}", xa[0], xb[0]);
    }
}
