//! A run records its end: N steps give N + 1 samples, t = 0, dt, ..., N dt =
//! duration, and the last sample is the state a run one step longer passes
//! through at its step N (the end is integrated, not extrapolated).

use dualarm::record::{Recorder, Summary};
use dualarm::Scenario;

fn record(duration: f64, dt: f64) -> Vec<dualarm::record::Sample> {
    let mut sc = Scenario::default();
    sc.sim.duration = duration;
    sc.sim.dt = Some(dt);
    let mut ex = sc.build().unwrap();
    let mut rec = Recorder::with_capacity(ex.steps + 1);
    ex.run(&mut rec).expect("the run reaches its end");
    rec.samples
}

#[test]
fn n_steps_give_n_plus_one_samples_ending_at_t_equal_duration() {
    let dt = 1e-3;
    let samples = record(0.5, dt);
    assert_eq!(samples.len(), 501);
    assert_eq!(samples[0].get("t"), 0.0);
    assert_eq!(samples[500].get("t"), 0.5);
    for (k, s) in samples.iter().enumerate() {
        assert_eq!(s.get("t"), k as f64 * dt, "t_k = k dt exactly");
    }
    // the summary's final errors are those of the last sample, at t = duration
    let summary = Summary::of(&samples);
    assert_eq!(summary.steps, 501);
    for (k, c) in ["e_x", "e_y", "e_theta"].iter().enumerate() {
        assert_eq!(summary.final_abs_error[k], samples[500].get(c).abs());
    }
}

#[test]
fn the_last_sample_equals_step_n_of_a_run_one_step_longer() {
    let dt = 1e-3;
    let short = record(0.3, dt);
    let long = record(0.3 + dt, dt);
    assert_eq!((short.len(), long.len()), (301, 302));
    // every column, bit for bit: the same state at t = 0.3, seen the same way
    let bits = |s: &dualarm::record::Sample| s.0.map(f64::to_bits);
    assert_eq!(bits(&short[300]), bits(&long[300]));
    assert_ne!(long[300].0, long[301].0, "the longer run moved on");
}

#[test]
fn a_summary_of_no_sample_has_no_figure() {
    // never a 0 that reads as a perfect run: NaN (null in summary.json), status failed
    let s = dualarm::record::Summary::of(&[]);
    assert!(s.max_abs_error.iter().chain(&s.final_abs_error).chain(&s.min_normal_force).all(|v| v.is_nan()), "{s:?}");
    assert!(s.max_abs_torque.is_nan());
    assert_eq!(s.status(false), "failed");
}

#[test]
fn a_summary_counts_errors_and_forces_while_held() {
    // the same samples, the later ones dropped: their errors and forces do not count
    let mut samples = record(0.05, 1e-3);
    let held = dualarm::record::column("held").unwrap();
    let e_y = dualarm::record::column("e_y").unwrap();
    let f1 = dualarm::record::column("f1").unwrap();
    let all = dualarm::record::Summary::of(&samples);
    for s in samples.iter_mut().skip(30) {
        s.0[held] = 0.0;
        s.0[e_y] = 43.0;
        s.0[f1] = -1e3;
    }
    let dropped = dualarm::record::Summary::of(&samples);
    let before = dualarm::record::Summary::of(&samples[..30]);
    assert_eq!(dropped.max_abs_error, before.max_abs_error);
    assert_eq!(dropped.min_normal_force, before.min_normal_force);
    assert_eq!(dropped.final_abs_error[1], 43.0, "the final error is the last sample's");
    assert!(dropped.dropped_at.is_some() && all.dropped_at.is_none());
}
