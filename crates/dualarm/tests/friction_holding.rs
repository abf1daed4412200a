//! The paper's controller on the finger-pad plant (reference scenario,
//! deviation 0.3): what holds the object and what drops it, and the
//! convergence of the pad plant to the rigid grasp as the pads stiffen.

use dualarm::control::squeeze::Squeeze;
use dualarm::record::{Recorder, Summary};
use dualarm::scenario::PlantKind;
use dualarm::Scenario;

fn friction_scenario(squeeze: Squeeze, dt: f64, duration: f64) -> Scenario {
    let mut sc = Scenario::default();
    sc.plant.kind = PlantKind::Friction;
    sc.controller.squeeze = squeeze;
    sc.sim.dt = Some(dt);
    sc.sim.duration = duration;
    sc
}

/// Runs a scenario; a run that ends early (a dropped object can drive an arm
/// into a singularity) keeps the samples before the end.
fn run(sc: &Scenario) -> (Vec<dualarm::record::Sample>, Option<String>) {
    let mut ex = sc.build().unwrap();
    let mut rec = Recorder::with_capacity(ex.steps);
    let end = ex.run(&mut rec).err().map(|e| e.to_string());
    (rec.samples, end)
}

#[test]
fn auto_squeeze_holds_the_reference_object() {
    let sc = friction_scenario(Squeeze::Auto, 1e-4, 3.0);
    let (samples, end) = run(&sc);
    let s = Summary::of(&samples);
    println!("auto: {s:?}, end {end:?}");
    assert!(end.is_none(), "{end:?}");
    assert_eq!(s.dropped_at, None);
    let margin = sc.controller.friction_margin;
    for i in 0..2 {
        assert!(s.max_slip[i] < 1e-3, "slip {} m", s.max_slip[i]);
        assert!(s.max_friction_ratio[i] < 1.0 - margin, "friction ratio {} against 1 − margin = {}", s.max_friction_ratio[i], 1.0 - margin);
    }
}

#[test]
fn without_a_moment_aware_squeeze_the_reference_object_is_dropped() {
    // the paper's F^d (no squeeze), and the cone-only `auto`: both drop the object within 0.1 s
    for squeeze in [Squeeze::Off, Squeeze::AutoForces] {
        let (samples, end) = run(&friction_scenario(squeeze, 1e-4, 0.3));
        let s = Summary::of(&samples);
        println!("{squeeze:?}: dropped at {:?}, max slip {:?}, run end {end:?}", s.dropped_at, s.max_slip);
        assert!(s.dropped_at.is_some_and(|t| t < 0.1), "{squeeze:?}: {s:?}");
    }
}

#[test]
fn pad_plant_approaches_the_rigid_grasp_as_the_pads_stiffen() {
    // stiff pads with high friction, squeezed by auto; the rigid plant under the same controller
    let (dt, duration) = (2e-5, 0.3);
    let mut rigid = friction_scenario(Squeeze::Auto, dt, duration);
    rigid.plant.kind = PlantKind::Rigid;
    let (reference, end) = run(&rigid);
    assert!(end.is_none());
    let mut errors = Vec::new();
    for scale in [1.0, 4.0, 16.0] {
        let mut sc = friction_scenario(Squeeze::Auto, dt, duration);
        let pad = &mut sc.plant.friction;
        pad.friction = 2.0;
        pad.stiffness *= scale;
        pad.tangential_stiffness *= scale;
        pad.damping *= scale.sqrt();
        pad.tangential_damping *= scale.sqrt();
        let (samples, end) = run(&sc);
        assert!(end.is_none() && samples.len() == reference.len(), "{end:?}");
        let err = samples
            .iter()
            .zip(&reference)
            .map(|(a, b)| ["x", "y", "theta"].iter().map(|c| (a.get(c) - b.get(c)).abs()).fold(0.0, f64::max))
            .fold(0.0, f64::max);
        println!("k = {:.1e} N/m: max |z_pad − z_rigid| over {duration} s = {err:.3e}", sc.plant.friction.stiffness);
        errors.push(err);
    }
    assert!(errors[1] < errors[0] && errors[2] < errors[1], "{errors:?}");
    assert!(errors[2] < 0.3 * errors[0], "{errors:?}");
}

/// After a drop the run goes on to its end: the controller lets go (τ = 0),
/// the object falls freely, and with no torque the mechanical energy of arms,
/// object and pads cannot grow (pad and bristle damping only take it away).
#[test]
fn after_a_drop_the_run_goes_on_and_the_object_falls_freely() {
    use dualarm::experiment::Loop;
    use dualarm::plant::Plant;
    let sc = friction_scenario(Squeeze::Off, 1e-4, 0.6);
    let mut ex = sc.build().unwrap();
    let mut log: Vec<(f64, f64, bool, f64, f64)> = Vec::new();
    let mut obs = |t: f64, x: &[f64], s: &Loop| {
        let np = s.plant_dim();
        let o = s.outputs().unwrap();
        log.push((
            t,
            s.plant.energy(&x[..np]).unwrap(),
            s.plant.measure(t, &x[..np], &mut dualarm::GraspKinematics::default()).unwrap(),
            o.kin.z.y,
            o.control.tau.norm(),
        ));
    };
    let mut x = ex.x0.clone();
    dualarm::sim::simulate(&mut ex.system, &mut x, 0.0, ex.dt, ex.steps, &mut obs).expect("the run reaches its end");
    assert_eq!(log.len(), ex.steps + 1);
    let drop = log.iter().position(|r| !r.2).expect("the paper's F^d drops the object");
    assert!(log[drop..].iter().all(|r| !r.2), "a drop is final");
    assert!(log[drop..].iter().all(|r| r.4 == 0.0), "the controller lets go");
    let e_drop = log[drop].1;
    let e_max = log[drop..].iter().map(|r| r.1).fold(f64::MIN, f64::max);
    println!("dropped at {:.4} s; energy {e_drop:.6} J then at most {e_max:.6} J; y from {:.4} to {:.4} m", log[drop].0, log[drop].3, log[log.len() - 1].3);
    assert!(e_max <= e_drop * (1.0 + 1e-6), "energy grew after the drop: {e_drop} -> {e_max}");
    // free fall from the drop: y falls by at least ½ g t² less what its upward speed at the drop bought it
    let (t0, y0) = (log[drop].0, log[drop].3);
    let (t1, y1) = (log[log.len() - 1].0, log[log.len() - 1].3);
    assert!(y1 < y0 - 0.4 * 9.8 * (t1 - t0).powi(2), "the object must fall: {y0} -> {y1}");
}
