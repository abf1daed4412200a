//! The stability bound of the sampled loop (`dualarm::sampled_stability`,
//! docs/digital-control.md#why-about-175-hz) against the measured threshold:
//! the lowest `controller.rate` at which the reference run tracks (completes
//! with every max error within 2x the continuous run's, docs/digital-control.md),
//! found by bisection to 1 Hz.

use dualarm::control::discretization::Discretization;
use dualarm::sampled_stability::{critical_rate, measured_threshold};
use dualarm::Scenario;

#[test]
fn the_bound_predicts_the_measured_threshold_within_3_percent() {
    let mut settings = Vec::new();
    // the reference (measured 177 Hz), Λ halved (110 Hz) and doubled (311 Hz), and the
    // issue's case without network bias and deviation with K_s = 60 (measured 349 Hz)
    settings.push(("reference", Scenario::default()));
    let mut s = Scenario::default();
    s.controller.gains.lambda = [175.0; 3];
    settings.push(("lambda 175", s));
    let mut s = Scenario::default();
    s.controller.gains.lambda = [700.0; 3];
    settings.push(("lambda 700", s));
    let mut s = Scenario::default();
    s.controller.rbf.w0 = 0.0;
    s.model.deviation = 0.0;
    s.controller.gains.ks = [60.0; 6];
    settings.push(("w0 0, deviation 0, ks 60", s));
    for (label, sc) in settings {
        let predicted = critical_rate(&sc.build().unwrap(), 200, 0, Discretization::Euler).unwrap().rate;
        let lo = (predicted * 0.9) as u32;
        let measured = measured_threshold(&sc, lo, (predicted * 1.1) as u32 + 1).unwrap();
        let measured = measured.unwrap_or_else(|| panic!("{label}: the threshold is not within 10 % of the predicted {predicted:.1} Hz"));
        let ratio = predicted / measured as f64;
        println!("{label}: predicted {predicted:.1} Hz, measured {measured} Hz, ratio {ratio:.4}");
        assert!((ratio - 1.0).abs() <= 0.03, "{label}: predicted {predicted:.1} Hz, measured {measured} Hz");
    }
}

#[test]
#[ignore = "issue 22 item 5, unfinished: fails (the bound predicts 86.8 Hz for the implicit design, not below 50 Hz)"]
fn the_implicit_design_is_predicted_stable_where_euler_is_not() {
    let ex = Scenario::default().build().unwrap();
    let euler = critical_rate(&ex, 50, 0, Discretization::Euler).unwrap().rate;
    let implicit = critical_rate(&ex, 50, 0, Discretization::Implicit).unwrap().rate;
    assert!(euler > 150.0, "{euler}");
    assert!(implicit < 50.0, "the implicit design should be stable down to robot rates: {implicit} Hz");
}
