//! RK4 with the network weights in factored form (`Rk4::step_factored`, the
//! default when the weight rate is rank one) against RK4 over the full state
//! (`Rk4::step_full`): the same method, so the two runs may differ by rounding
//! only. Checked on the rigid reference run, on the pad plant with the object
//! held and with it dropped (where the controller stops adapting), and the
//! fallback to the full state when an update-law modification reads Ŵ.

use dualarm::experiment::Experiment;
use dualarm::sim::rk4::Rk4;
use dualarm::sim::System;
use dualarm::Scenario;

/// Runs `ex` for its whole duration both ways; returns the largest difference
/// of each state entry over all steps relative to that entry's largest
/// magnitude (or absolute, below 1), and the final states.
fn compare(ex: &Experiment) -> (f64, Vec<f64>, Vec<f64>) {
    let (mut full, mut fact) = (ex.system.clone(), ex.system.clone());
    let (mut xf, mut xk) = (ex.x0.clone(), ex.x0.clone());
    let mut rk = Rk4::new(xf.len());
    let block = fact.factored_block().expect("the paper controller's weight rate is rank one");
    let mut scale = vec![1.0f64; xf.len()];
    let mut worst = 0.0f64;
    for k in 0..ex.steps {
        let t = k as f64 * ex.dt;
        rk.step_full(&mut full, t, &mut xf, ex.dt, &mut ()).unwrap();
        rk.step_factored(&mut fact, t, &mut xk, ex.dt, &mut (), block.clone()).unwrap();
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
    assert_eq!(ex.system.factored_block(), None);
    let ex = Scenario::default().build().unwrap();
    let np = ex.system.plant_dim();
    assert_eq!(ex.system.factored_block(), Some(np..np + 300));
}
