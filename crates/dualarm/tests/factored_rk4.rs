//! RK4 with the network weights in factored form (`FactoredRk4`, which
//! `Experiment::run` takes when the weight rate is rank one) against RK4 over
//! the full state (`Rk4`): the same method, so the two runs may differ by
//! rounding only. Checked on the rigid reference run, on the pad plant with
//! the object held and with it dropped (where the controller stops adapting),
//! the fallback to the full state when an update-law modification reads Ŵ,
//! and a controller of one's own wrapping the paper's, which forwards only
//! what the trait requires: it integrates with plain RK4, correctly.

use dualarm::control::{ControlOutputs, Controller};
use dualarm::experiment::{Experiment, FactoredRk4};
use dualarm::sim::rk4::Rk4;
use dualarm::sim::System;
use dualarm::{ClosedLoop, GraspKinematics, Reference, Scenario};

/// Runs `ex` for its whole duration both ways; returns the largest difference
/// of each state entry over all steps relative to that entry's largest
/// magnitude (or absolute, below 1), and the final states.
fn compare(ex: &Experiment) -> (f64, Vec<f64>, Vec<f64>) {
    let (mut full, mut fact) = (ex.system.clone(), ex.system.clone());
    let (mut xf, mut xk) = (ex.x0.clone(), ex.x0.clone());
    let mut rk = Rk4::new(xf.len());
    let mut fk = FactoredRk4::new(&fact).expect("the paper controller's weight rate is rank one");
    let mut scale = vec![1.0f64; xf.len()];
    let mut worst = 0.0f64;
    for k in 0..ex.steps {
        let t = k as f64 * ex.dt;
        rk.step_observed(&mut full, t, &mut xf, ex.dt, &mut ()).unwrap();
        fk.step_observed(&mut fact, t, &mut xk, ex.dt, &mut ()).unwrap();
        for i in 0..xf.len() {
            scale[i] = scale[i].max(xf[i].abs());
            let d = (xf[i] - xk[i]).abs() / scale[i];
            assert!(d.is_finite(), "entry {i} at step {k}: {} vs {}", xf[i], xk[i]);
            worst = worst.max(d);
        }
    }
    (worst, xf, xk)
}

#[test]
fn factored_weights_round_like_the_full_state_on_the_reference_run() {
    let ex = Scenario::default().build().unwrap();
    let (worst, xf, xk) = compare(&ex);
    println!("rigid reference, 3000 steps: largest relative state difference {worst:e}");
    // measured 2.6e-14; a wrong stage weight (e.g. a dropped correction term) gives > 1e-6
    assert!(worst < 1e-11, "{worst:e}");
    assert_ne!(xf, xk, "the two forms round differently, so bit-equality would mean one path was not taken");
}

#[test]
fn factored_weights_on_the_pad_plant_held_and_dropped() {
    for (squeeze, dropped) in [(dualarm::control::squeeze::Squeeze::Auto, false), (dualarm::control::squeeze::Squeeze::Off, true)] {
        let mut sc = Scenario::default();
        sc.plant.kind = dualarm::scenario::PlantKind::Friction;
        sc.controller.squeeze = squeeze;
        sc.sim.dt = Some(1e-4);
        sc.sim.duration = 0.3;
        let ex = sc.build().unwrap();
        let (worst, xf, _) = compare(&ex);
        println!("pads, squeeze {squeeze:?}: largest relative state difference {worst:e}");
        assert!(worst < 1e-9, "squeeze {squeeze:?}: {worst:e}");
        // with the object dropped the weights stop adapting: they must have stopped in both forms
        let np = ex.system.plant_dim();
        let moved = xf[np..np + 300].iter().any(|w| (w - 6.0).abs() > 1e-3);
        assert!(moved, "the weights adapt before any drop");
        if dropped {
            let mut sys = ex.system.clone();
            let mut dx = vec![0.0; xf.len()];
            sys.derivative(sc.sim.duration, &xf, &mut dx).unwrap();
            assert!(dx[np..].iter().all(|&r| r == 0.0), "a dropped object: the controller has stopped adapting");
        }
    }
}

#[test]
fn an_update_law_that_reads_the_weights_uses_the_full_state() {
    let mut sc = Scenario::default();
    sc.controller.adaptation.sigma = Some(0.1);
    let ex = sc.build().unwrap();
    assert!(FactoredRk4::new(&ex.system).is_none());
    let ex = Scenario::default().build().unwrap();
    assert!(FactoredRk4::new(&ex.system).is_some());
}

/// A controller of one's own around another: it forwards the three methods
/// the trait requires and `project_state`, nothing else (the records' ‖Ŵ‖ it
/// leaves to the default, NaN).
struct Wrapper<C>(C);

impl<C: Controller> Controller for Wrapper<C> {
    fn state_dim(&self) -> usize {
        self.0.state_dim()
    }
    fn initial_state(&self, x: &mut [f64]) {
        self.0.initial_state(x)
    }
    fn control(&mut self, t: f64, kin: &GraspKinematics, r: &Reference, state: &[f64], dstate: &mut [f64]) -> ControlOutputs {
        self.0.control(t, kin, r, state, dstate)
    }
    fn project_state(&self, state: &mut [f64]) {
        self.0.project_state(state)
    }
}

#[test]
fn a_wrapper_forwarding_only_control_integrates_the_paper_controller_with_full_rk4() {
    let mut sc = Scenario::default();
    sc.sim.duration = 0.5;
    let mut ex = sc.build().unwrap();
    // the experiment's own run: factored RK4
    let mut factored = dualarm::record::Recorder::default();
    ex.run(&mut factored).unwrap();
    // the same loop, unwrapped, with plain RK4
    let mut plain_loop = ex.system.clone();
    let mut x_plain = ex.x0.clone();
    let mut plain = dualarm::record::Recorder::default();
    dualarm::simulate(&mut plain_loop, &mut x_plain, 0.0, ex.dt, ex.steps, &mut plain).unwrap();
    // the wrapper, from its own initial state
    let mut wrapped = ClosedLoop::new(ex.system.plant.clone(), Wrapper(ex.system.controller.clone()), ex.system.trajectory);
    let mut x = wrapped.initial_state(&ex.start_pose()).unwrap();
    assert_eq!(x, ex.x0);
    let mut rec = dualarm::record::Recorder::default();
    dualarm::simulate(&mut wrapped, &mut x, 0.0, ex.dt, ex.steps, &mut rec).unwrap();
    assert_eq!(x, x_plain, "the wrapper integrates exactly as the unwrapped loop under plain RK4");
    let col = dualarm::record::column("e_x").unwrap();
    let mut worst = 0.0f64;
    for (a, b) in rec.samples.iter().zip(&factored.samples) {
        worst = worst.max((a.0[col] - b.0[col]).abs());
    }
    // measured: a few 1e-16 m apart; start-of-step weights (the trap) would be ~1e-6 m off
    assert!(worst < 1e-12, "wrapper vs the experiment's factored run: |Δe_x| up to {worst:e} m");
    assert!(rec.samples.iter().all(|s| s.get("w_hat_norm").is_nan()), "a controller that does not report ‖Ŵ‖ is recorded as unknown");
}

#[test]
fn a_state_of_the_wrong_length_is_refused() {
    let mut sc = Scenario::default();
    sc.sim.duration = 0.01;
    let ex = sc.build().unwrap();
    // the paper controller's 302 states with a stateless controller
    let mut lp = ClosedLoop::new(ex.system.plant.clone(), dualarm::control::Passive, ex.system.trajectory);
    let mut x = ex.x0.clone();
    let e = dualarm::simulate(&mut lp, &mut x, 0.0, ex.dt, ex.steps, &mut ()).unwrap_err();
    assert!(e.to_string().contains("the state has 308 entries, the system 6"), "{e}");
}
