//! The Rosenbrock-W method ROS34PW2 (`sim.integrator = "rosw"`,
//! [`crate::sim::rosenbrock_w`]) for the scenario's closed loop with the
//! paper's network law, Ŵ carried in factored form as [`super::FactoredRk4`]
//! carries it (docs/model.md#integration-and-the-closed-loop): one concrete
//! stepper, chosen by [`super::Experiment::run`]; every other loop takes the
//! plain [`crate::sim::rosenbrock_w::RosenbrockW`].
//!
//! J holds the plant's stiff forces only, so Ŵ is treated explicitly and
//! its stage values are linear in the stage rates `K_k = Γ h_k ξ_kᵀ`. With the
//! method's `u_j = γh f_j + γ Σ_{l<j} c_jl u_l` the weights' part of u_j is
//! `Σ_{k≤j} β_jk K_k`, `β_jj = γh`, `β_jk = γ Σ_{l=k}^{j−1} c_jl β_lk`; stage i's
//! weights are `Ŵ_n + Σ_{k<i} s_ik K_k`, `s_ik = Σ_{j=k}^{i−1} a_ij β_jk`, and
//! the step ends in one rank-4 update `Ŵ_n + Σ_k w_k K_k`, `w_k = Σ_{i≥k} m_i β_ik`.
//! The controller needs `Ŵ_iᵀ h_i = Ŵ_nᵀ h_i + Σ_k s_ik Γ (h_k·h_i) ξ_k`
//! ([`AdaptiveController::control_factored`]).

use core::ops::Range;

use super::factored_rk4::{rank_one, stage};
use super::Loop;
use crate::control::adaptive::{AdaptiveController, FactoredStages};
use crate::control::Controller;
use crate::error::SimError;
use crate::sim::rosenbrock_w::{scaled_error, StepControl, Tableau, Verdict, MAX_STAGES};
use crate::sim::{check_state_length, LinearlyImplicit, Observer, System};

/// The factored Rosenbrock-W stepper of a [`Loop`] whose controller is the
/// adaptive one with the paper's network law.
#[derive(Debug, Clone)]
pub struct FactoredRosW {
    tableau: Tableau,
    u: [Vec<f64>; MAX_STAGES],
    arg: Vec<f64>,
    f0: Vec<f64>,
    f: Vec<f64>,
    err: Vec<f64>,
    scale: Vec<f64>,
    trial: Vec<f64>,
    stages: FactoredStages,
    /// Ŵ's entries in the state.
    weights: Range<usize>,
}

/// A step's coefficients of the weights' stage rates (module docs): the
/// shifts `s_ik` of each stage and the final weights `w_k`, for a sub-step of `h`.
fn weight_coefficients(tb: &Tableau, h: f64) -> ([[f64; 4]; MAX_STAGES], [f64; 4]) {
    let s = tb.stages;
    let mut beta = [[0.0; MAX_STAGES]; MAX_STAGES];
    for j in 0..s {
        beta[j][j] = tb.gamma * h;
        for k in 0..j {
            beta[j][k] = tb.gamma * (k..j).map(|l| tb.c[j][l] * beta[l][k]).sum::<f64>();
        }
    }
    let mut shifts = [[0.0; 4]; MAX_STAGES];
    for i in 0..s {
        for k in 0..i {
            shifts[i][k] = (k..i).map(|j| tb.a[i][j] * beta[j][k]).sum();
        }
    }
    let mut w = [0.0; 4];
    for k in 0..s {
        w[k] = (k..s).map(|i| tb.m[i] * beta[i][k]).sum();
    }
    (shifts, w)
}

impl FactoredRosW {
    /// The stepper for `system`, None unless its controller is the adaptive
    /// one with the paper's network law (then the plain `RosenbrockW` applies).
    pub fn new(system: &Loop) -> Option<Self> {
        let c = rank_one(system)?;
        let net = c.network()?;
        let n = system.dim();
        let start = system.plant_dim();
        let v = || vec![0.0; n];
        Some(Self {
            tableau: Tableau::ros34pw2(),
            u: std::array::from_fn(|_| v()),
            arg: v(),
            f0: v(),
            f: v(),
            err: v(),
            scale: v(),
            trial: v(),
            stages: FactoredStages::new(net.nodes()),
            weights: start..start + c.weight_count(),
        })
    }

    /// The stages of a sub-step of `h` from `(t, x)` whose first stage is
    /// evaluated (`f0`, and stage 0 of `stages`) and whose W is factorised:
    /// the new state outside Ŵ into `trial`, the error estimate into `err`.
    fn attempt(&mut self, system: &mut Loop, t: f64, x: &[f64], h: f64, shifts: &[[f64; 4]; MAX_STAGES]) -> Result<(), SimError> {
        let tb = self.tableau;
        let (a, b) = (self.weights.start, self.weights.end);
        let gh = tb.gamma * h;
        // the stage argument holds Ŵ_n throughout
        self.arg[a..b].copy_from_slice(&x[a..b]);
        for i in 0..tb.stages {
            if i > 0 {
                for r in [0..a, b..x.len()] {
                    self.arg[r.clone()].copy_from_slice(&x[r.clone()]);
                    for j in 0..i {
                        let c = tb.a[i][j];
                        if c != 0.0 {
                            for (o, u) in self.arg[r.clone()].iter_mut().zip(&self.u[j][r.clone()]) {
                                *o += c * u;
                            }
                        }
                    }
                }
                stage(&mut self.stages, system, t + tb.alpha[i] * h, &self.arg, &mut self.f, i, &shifts[i])?;
            }
            let f = if i == 0 { &self.f0 } else { &self.f };
            let (done, rest) = self.u.split_at_mut(i);
            let ui = &mut rest[0];
            for r in [0..a, b..x.len()] {
                for (o, f) in ui[r.clone()].iter_mut().zip(&f[r.clone()]) {
                    *o = gh * f;
                }
                for (j, uj) in done.iter().enumerate() {
                    let c = tb.gamma * tb.c[i][j];
                    for (o, u) in ui[r.clone()].iter_mut().zip(&uj[r.clone()]) {
                        *o += c * u;
                    }
                }
            }
            system.solve_implicit(ui);
        }
        for r in [0..a, b..x.len()] {
            self.trial[r.clone()].copy_from_slice(&x[r.clone()]);
            self.err[r.clone()].fill(0.0);
            for i in 0..tb.stages {
                let (m, e) = (tb.m[i], tb.e[i]);
                for ((o, q), u) in self.trial[r.clone()].iter_mut().zip(self.err[r.clone()].iter_mut()).zip(&self.u[i][r.clone()]) {
                    *o += m * u;
                    *q += e * u;
                }
            }
        }
        Ok(())
    }

    /// Advances `x` from `t` to `t_end` in error-controlled sub-steps,
    /// handing `(t, x)` to `observer` after the first evaluation.
    pub fn advance<O: Observer<Loop>>(
        &mut self,
        system: &mut Loop,
        control: &mut StepControl,
        t: f64,
        t_end: f64,
        x: &mut [f64],
        observer: &mut O,
    ) -> Result<(), SimError> {
        system.error_scale(&mut self.scale);
        let (a, b) = (self.weights.start, self.weights.end);
        let mut now = t;
        let mut first = true;
        while now < t_end {
            stage(&mut self.stages, system, now, x, &mut self.f0, 0, &[0.0; 4])?;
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
                let (shifts, w) = weight_coefficients(&self.tableau, h);
                let err = match self.attempt(system, now, x, h, &shifts) {
                    Ok(()) => scaled_error(&self.err, &self.scale),
                    Err(_) => f64::INFINITY,
                };
                let clipped = h < control.h();
                if control.judge(now, h, clipped, err)? == Verdict::Accept {
                    x[..a].copy_from_slice(&self.trial[..a]);
                    x[b..].copy_from_slice(&self.trial[b..]);
                    if let Some(net) = rank_one(system).and_then(AdaptiveController::network) {
                        self.stages.advance_combination(net, &mut x[a..b], &w);
                    }
                    now = if t_end - now <= h * (1.0 + 1e-12) { t_end } else { now + h };
                    break;
                }
            }
        }
        Ok(())
    }

    /// Integrates `system` from `x` at `t0` over `steps` steps of `dt`, each in
    /// error-controlled sub-steps, observed as `RosenbrockW::simulate` does.
    pub fn simulate<O: Observer<Loop>>(&mut self, system: &mut Loop, x: &mut [f64], t0: f64, dt: f64, steps: usize, observer: &mut O) -> Result<(), SimError> {
        check_state_length(system, x, t0)?;
        let mut control = StepControl::new(dt);
        for k in 0..steps {
            self.advance(system, &mut control, t0 + k as f64 * dt, t0 + (k + 1) as f64 * dt, x, observer)?;
        }
        let t = t0 + steps as f64 * dt;
        system.derivative(t, x, &mut self.f0)?;
        observer.observe(t, x, system);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_weight_coefficients_of_rk4_like_tables_are_their_combinations() {
        // with Γ = γ I (c = 0) the stage weights are a_ij γ h and the final m_i γ h
        let tb = Tableau::ros34pw2();
        let (shifts, w) = weight_coefficients(&tb, 1e-3);
        // Σ_k w_k K_k must equal Σ_i m_i u_i when every K is 1 (u_j = γh + γ Σ c_jl u_l)
        let mut u = [0.0; 4];
        for j in 0..4 {
            u[j] = tb.gamma * 1e-3 + tb.gamma * (0..j).map(|l| tb.c[j][l] * u[l]).sum::<f64>();
        }
        let direct: f64 = (0..4).map(|i| tb.m[i] * u[i]).sum();
        assert!((w.iter().sum::<f64>() - direct).abs() < 1e-18, "{w:?} vs {direct}");
        for i in 0..4 {
            let stage: f64 = (0..i).map(|j| tb.a[i][j] * u[j]).sum();
            assert!((shifts[i].iter().sum::<f64>() - stage).abs() < 1e-18);
        }
        // consistency: the weights' update over a step is h times the rate (Σ b = 1)
        assert!((w.iter().sum::<f64>() - 1e-3).abs() < 1e-15, "{}", w.iter().sum::<f64>());
    }
}
