//! The ROS2 integrator (`sim.integrator = "ros2"`) on the pad plant's
//! reference (`squeeze = "auto"`, 3 s) against RK4 at 1e-4 s, and its
//! stability at a step 10× past RK4's bound (docs/benchmarks.md quotes the
//! figures against a fine RK4 reference at 2.5e-5 s).

use dualarm::record::{column, Recorder, Sample};
use dualarm::sim::Integrator;
use dualarm::Scenario;

fn run(integrator: Integrator, dt: f64) -> Vec<Sample> {
    let mut sc = Scenario::default();
    sc.plant.kind = dualarm::scenario::PlantKind::Friction;
    sc.controller.squeeze = dualarm::control::squeeze::Squeeze::Auto;
    sc.sim.integrator = integrator;
    sc.sim.dt = Some(dt);
    let mut ex = sc.build().unwrap();
    let mut rec = Recorder::with_capacity(ex.steps + 1);
    ex.run(&mut rec).unwrap();
    rec.samples
}

#[test]
fn ros2_tracks_the_rk4_reference_on_the_pad_plant() {
    let reference = run(Integrator::Rk4, 1e-4);
    let ros2 = run(Integrator::Ros2, 5e-4);
    assert_eq!((ros2.len() - 1) * 5, reference.len() - 1);
    let cols = ["x", "y", "theta"].map(|c| column(c).unwrap());
    let (mut onset, mut after) = ([0.0f64; 3], [0.0f64; 3]);
    for (k, s) in ros2.iter().enumerate() {
        let r = &reference[5 * k];
        for (a, &c) in cols.iter().enumerate() {
            let d = (s.0[c] - r.0[c]).abs();
            assert!(d.is_finite());
            if s.0[0] < 0.1 {
                onset[a] = onset[a].max(d);
            } else {
                after[a] = after[a].max(d);
            }
        }
    }
    println!("ROS2 5e-4 s vs RK4 1e-4 s, max |Δ(x, y, θ)|: {onset:?} before 0.1 s, {after:?} after");
    // measured: 9.5e-5 m, 2.9e-5 m, 1.5e-3 rad in the squeeze's onset; 7e-6 m, 9e-6 m, 9e-6 rad after
    assert!(onset[0] < 2e-4 && onset[1] < 6e-5 && onset[2] < 3e-3, "{onset:?}");
    assert!(after[0] < 2e-5 && after[1] < 2e-5 && after[2] < 2e-5, "{after:?}");
    // the object is still held throughout
    let held = column("held").unwrap();
    assert!(ros2.iter().all(|s| s.0[held] == 1.0));
}
