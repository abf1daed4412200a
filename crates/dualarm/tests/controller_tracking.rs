//! Plant and controller together: with an exact model, eq. (14) and computed
//! torque track the path to integration error, and eq. (14)'s Lyapunov
//! function decreases as Lemma 2 says.

use dualarm::experiment::Loop;
use dualarm::record::{Recorder, Summary};
use dualarm::scenario::ControllerKind;
use dualarm::sim::simulate;
use dualarm::Scenario;
use nalgebra::{Matrix3, Vector3, Vector6};

fn summary(kind: ControllerKind, deviation: f64) -> Summary {
    let mut sc = Scenario::default();
    sc.controller.kind = kind;
    sc.model.deviation = deviation;
    let mut ex = sc.build().unwrap();
    let mut rec = Recorder::with_capacity(ex.steps);
    ex.run(&mut rec).unwrap();
    Summary::of(&rec.samples)
}

#[test]
fn exact_model_tracks_to_integration_error() {
    for kind in [ControllerKind::Eq14, ControllerKind::ComputedTorque] {
        let s = summary(kind, 0.0);
        println!("{kind:?}, deviation 0: max |e| = {:?}", s.max_abs_error);
        assert_eq!(s.steps, 3001, "3000 steps and the end: t = 0, 0.001, ..., 3");
        for e in s.max_abs_error {
            assert!(e < 1e-8, "{kind:?}: max error {e:e}");
        }
    }
    // and the same check fails when the model is wrong: it is not vacuous
    let s = summary(ControllerKind::Eq14, 0.3);
    assert!(s.max_abs_error.iter().any(|e| *e > 1e-5), "{:?}", s.max_abs_error);
}

/// `V = ½ sᵀ (Aᵀ H_p) s` with `Aᵀ H_p = H_z + Σ A_iᵀ H_i A_i` (exact model).
fn lyapunov(sys: &Loop, lambda: f64) -> (f64, f64) {
    let o = sys.outputs().unwrap();
    let k = &o.kin;
    let r = &o.reference;
    let model = match &sys.plant {
        dualarm::experiment::AnyPlant::Rigid(p) => p.model().clone(),
        #[allow(unreachable_patterns)]
        _ => unreachable!("rigid plant"),
    };
    let mut m: Matrix3<f64> = model.object.mass_matrix();
    for i in 0..2 {
        m += k.a[i].transpose() * model.arms[i].mass_matrix(&k.q()[i]) * k.a[i];
    }
    let s: Vector3<f64> = (r.z_dot - k.z_dot) + lambda * (r.z - k.z);
    let xi = Vector6::from_iterator((k.a[0] * s).iter().chain((k.a[1] * s).iter()).copied());
    (0.5 * s.dot(&(m * s)), 15.0 * xi.norm_squared())
}

#[test]
fn lemma_2_lyapunov_function_decreases_at_the_rate_of_the_damping() {
    let mut sc = Scenario::default();
    sc.controller.kind = ControllerKind::Eq14;
    sc.model.deviation = 0.0;
    sc.sim.initial_offset = [0.01, -0.005, 0.02];
    sc.sim.dt = Some(1e-4);
    sc.sim.duration = 0.5;
    let mut ex = sc.build().unwrap();
    let mut v = Vec::new();
    let mut rate = Vec::new();
    let mut obs = |_t: f64, _x: &[f64], s: &Loop| {
        let (vv, r) = lyapunov(s, 350.0);
        v.push(vv);
        rate.push(r);
    };
    let mut x = ex.x0.clone();
    simulate(&mut ex.system, &mut x, 0.0, ex.dt, ex.steps, &mut obs).unwrap();
    // V decreases at every step, and V(t) − V(0) = −∫ ξᵀ K_s ξ dt (trapezoid rule)
    let mut integral = 0.0;
    let mut worst: f64 = 0.0;
    for k in 1..v.len() {
        assert!(v[k] < v[k - 1], "V rose at step {k}: {} -> {}", v[k - 1], v[k]);
        integral += 0.5 * (rate[k] + rate[k - 1]) * ex.dt;
        worst = worst.max((v[k] - v[0] + integral).abs());
    }
    println!("V(0) = {:.6e}, V(end) = {:.3e}, max |V(t) − V(0) + ∫ξᵀK_sξ| = {worst:.3e} ({:.2e} of V(0))", v[0], v[v.len() - 1], worst / v[0]);
    assert!(v[v.len() - 1] < 1e-4 * v[0], "V decayed only to {:e}", v[v.len() - 1]);
    assert!(worst < 1e-4 * v[0], "balance off by {worst:e}");
}
