//! The `optimal` squeeze on the finger-pad plant, reference scenario (deviation
//! 0.3, dt = 1e-4, 3 s): it holds the object for Ŵ(0) = 0 and 6 and both f0
//! variants, and the pads' actual wrenches stay inside their cones wherever
//! the controller's prediction said they would.
//!
//! Tolerance: the prediction is the controller's rigid-grasp model; the pads are
//! compliant (k_n = 1e7 N/m), so the delivered wrench lags and rings about the
//! predicted one. The law aims at cone ratio 1 − m = 0.8 (margin m = 0.2); the
//! test accepts 0.8 + 0.05 while the arms track (measured: at most 0.788
//! after the first 0.1 s in all four runs). With Ŵ(0) = 6 the network's initial
//! bias is a torque step at t = 0 that the rigid prediction cannot follow
//! (the pads' compliant transient: pad 2 lifts off for 0.3 ms and pad 1 reaches
//! its cone's edge, docs/holding.md, *Optimal squeeze*): for those runs the test
//! asserts that every such sample lies in that start transient (t < 0.1 s).

use dualarm::control::nominal::Variant;
use dualarm::control::squeeze::Squeeze;
use dualarm::record::{Recorder, Summary};
use dualarm::scenario::PlantKind;
use dualarm::Scenario;

const TOLERANCE: f64 = 0.05;
const START_TRANSIENT: f64 = 0.1;

#[test]
fn optimal_holds_the_reference_object_for_both_initial_weights_and_variants() {
    for variant in [Variant::Paper, Variant::Split] {
        for w0 in [0.0, 6.0] {
            let mut sc = Scenario::default();
            sc.plant.kind = PlantKind::Friction;
            sc.sim.dt = Some(1e-4);
            sc.controller.squeeze = Squeeze::Optimal;
            sc.controller.variant = variant;
            sc.controller.rbf.w0 = w0;
            let mut ex = sc.build().unwrap();
            let mut rec = Recorder::with_capacity(ex.steps);
            let end = ex.run(&mut rec);
            let s = Summary::of(&rec.samples);
            let what = format!("{variant:?}, W(0) = {w0}");
            println!("{what}: max cone ratio {:?}, max |e| {:?}, max |tau| {:.1}", s.max_cone_ratio, s.max_abs_error, s.max_abs_torque);
            assert!(end.is_ok(), "{what}: {end:?}");
            assert_eq!(s.dropped_at, None, "{what}");
            let last = rec.samples.last().map_or(0.0, |r| r.get("t"));
            assert!(last >= sc.sim.duration - 0.5 * ex.dt, "{what}: the record ends at {last} s");
            assert_eq!(s.squeeze_infeasible_steps, 0, "{what}: without a force cap the cones are always reachable");
            let limit = 1.0 - sc.controller.friction_margin + TOLERANCE;
            let mut outside = 0;
            for row in &rec.samples {
                // the prediction said inside (a feasible step): the delivered wrench must be
                let ratio = row.get("cone_ratio1").max(row.get("cone_ratio2"));
                if row.get("squeeze_violation") == 0.0 && ratio > limit {
                    outside += 1;
                    assert!(w0 != 0.0 && row.get("t") < START_TRANSIENT, "{what}: cone ratio {ratio} > {limit} at t = {}", row.get("t"));
                }
            }
            println!("{what}: {outside} samples outside in the start transient");
        }
    }
}

#[test]
fn the_paper_variant_predicts_contact_moments_at_rest_and_the_split_variant_none() {
    // docs/holding.md, *Why `auto` and the split variant drop the object*: the
    // moment that `auto` squeezes against is in the controller's own prediction
    // for the paper variant (the object counted twice), not for the split one
    use dualarm::control::Controller;
    use dualarm::experiment::AnyController;
    for (variant, expected) in [(Variant::Paper, 1.45), (Variant::Split, 0.0)] {
        let mut sc = Scenario::default();
        sc.plant.kind = PlantKind::Friction;
        sc.sim.dt = Some(1e-4);
        sc.controller.variant = variant;
        sc.controller.rbf.w0 = 0.0;
        let ex = sc.build().unwrap();
        let mut sys = ex.system.clone();
        let np = sys.plant_dim();
        let kin = dualarm::GraspKinematics::measured(&sys.plant, 0.0, &ex.x0[..np]).unwrap();
        let r = sys.trajectory.at(0.0);
        let xc = ex.x0[np..].to_vec();
        let mut dstate = vec![0.0; xc.len()];
        let out = sys.controller.control(0.0, &kin, &r, &xc, &mut dstate);
        let AnyController::Adaptive(c) = &sys.controller else { unreachable!() };
        let p = c.predicted_wrenches(&kin, &out.tau);
        println!("{variant:?}: predicted at t = 0 without a squeeze: {p:?}");
        assert!((p[0].n - expected).abs() < 0.01 && (p[1].n + expected).abs() < 0.01, "{variant:?}: {p:?}");
    }
}
