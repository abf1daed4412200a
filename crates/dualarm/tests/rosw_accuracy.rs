//! The Rosenbrock-W integrator (`sim.integrator = "rosw"`, ROS34PW2 with
//! error-controlled sub-steps) on the pad plant against a converged reference,
//! RK4 at 1e-5 s, sampled every 1 ms (docs/benchmarks.md quotes the figures).
//!
//! Held run (`squeeze = "auto"`, 3 s): the object's pose within 1e-6 m (rad)
//! of the reference at every sample. Dropped run (`squeeze = "auto"`,
//! `rbf.w0 = 0`): dropped in the same 1 ms sample, and x, y within 1e-6 m
//! while the pads hold it before the slip that ends in the drop; θ there is
//! 5.6e-6 rad off (measured), above the bar, and pinned below 1e-5 rad.
//! After the slip no integrator here stays within 1e-6 of the reference,
//! which is itself not converged to that level (RK4 at 2e-5 s is 5e-5 m from
//! it at 0.3 s; RK4 at 1e-4 s, the default, 1.2e-3 m; this method 4.1e-4 m).

use dualarm::experiment::Loop;
use dualarm::sim::Integrator;
use dualarm::Scenario;

/// The pose (x, y, θ) and whether the object is held, every `every`-th sample.
fn run(integrator: Integrator, dt: f64, w0: f64, duration: f64, every: usize) -> Vec<([f64; 3], bool)> {
    let mut sc = Scenario::default();
    sc.plant.kind = dualarm::scenario::PlantKind::Friction;
    sc.controller.squeeze = dualarm::control::squeeze::Squeeze::Auto;
    sc.controller.rbf.w0 = w0;
    sc.sim.duration = duration;
    sc.sim.integrator = integrator;
    sc.sim.dt = Some(dt);
    let mut ex = sc.build().unwrap();
    assert_eq!(ex.dt, dt);
    let mut out = Vec::with_capacity(ex.steps / every + 2);
    let mut k = 0usize;
    let mut obs = |_t: f64, _x: &[f64], s: &Loop| {
        if k.is_multiple_of(every) {
            let o = s.outputs().expect("observed after an evaluation");
            out.push(([o.kin.z[0], o.kin.z[1], o.kin.z[2]], o.plant.held));
        }
        k += 1;
    };
    ex.run(&mut obs).unwrap();
    out
}

/// Largest |Δ| of each pose entry over the samples `range` of two runs.
fn worst(a: &[([f64; 3], bool)], b: &[([f64; 3], bool)], range: std::ops::Range<usize>) -> [f64; 3] {
    let mut m = [0.0f64; 3];
    for k in range {
        for i in 0..3 {
            let d = (a[k].0[i] - b[k].0[i]).abs();
            assert!(d.is_finite(), "sample {k}");
            m[i] = m[i].max(d);
        }
    }
    m
}

#[test]
fn rosw_holds_the_pad_pose_within_1e6_of_fine_rk4_on_the_held_run() {
    let reference = run(Integrator::Rk4, 1e-5, 6.0, 3.0, 100);
    let rosw = run(Integrator::Rosw, 1e-3, 6.0, 3.0, 1);
    assert_eq!(rosw.len(), 3001);
    assert_eq!(reference.len(), rosw.len());
    let m = worst(&rosw, &reference, 0..rosw.len());
    println!("rosw vs RK4 1e-5 s, held run, max |Δ(x, y, θ)| = {m:?}");
    assert!(m.iter().all(|&d| d <= 1e-6), "{m:?}");
    assert!(rosw.iter().all(|s| s.1), "the reference run holds the object throughout");
    // the bar can fail: ROS2 at 5e-4 s is about 1e-4 m off in the squeeze's onset
    let ros2 = run(Integrator::Ros2, 5e-4, 6.0, 0.1, 2);
    let m2 = worst(&ros2, &reference, 0..ros2.len());
    assert!(m2.iter().any(|&d| d > 1e-5), "{m2:?}");
}

#[test]
fn rosw_drops_the_pad_object_in_the_same_sample_as_fine_rk4() {
    let reference = run(Integrator::Rk4, 1e-5, 0.0, 0.3, 100);
    let rosw = run(Integrator::Rosw, 1e-3, 0.0, 0.3, 1);
    assert_eq!(reference.len(), rosw.len());
    let dropped = |r: &[([f64; 3], bool)]| r.iter().position(|s| !s.1).expect("this run drops the object");
    let k = dropped(&reference);
    assert_eq!(dropped(&rosw), k, "drop sample");
    // before the slip that ends in the drop (t < 50 ms; the drop comes at about 89 ms)
    let m = worst(&rosw, &reference, 0..50);
    println!("rosw vs RK4 1e-5 s, dropped run (drop at sample {k}), max |Δ(x, y, θ)| before 50 ms = {m:?}");
    // measured 5.4e-7 m, 3.8e-7 m, 5.6e-6 rad
    assert!(m[0] <= 1e-6 && m[1] <= 1e-6 && m[2] <= 1e-5, "{m:?}");
}
