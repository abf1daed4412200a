//! The paper controller's step, eq. (19) (`Controller::control` of the
//! reference scenario's `paper` controller, which writes the rates of all 300
//! weights) at a state on the reference path (issue 16's fourth row, goal
//! ≤ 100 ns); and the same evaluation as the continuous loop's RK4 makes it,
//! at a stage with the weights in factored form (`AdaptiveController::control_factored`).

use criterion::{criterion_group, criterion_main, Criterion};
use dualarm::control::adaptive::FactoredStages;
use dualarm::control::Controller;
use dualarm::experiment::AnyController;
use std::hint::black_box;

mod common;

fn bench(c: &mut Criterion<common::Clock>) {
    let (ex, x) = common::reference_state();
    let mut sys = ex.system.clone();
    let np = sys.plant_dim();
    let kin = dualarm::GraspKinematics::measured(&sys.plant, common::T_STATE, &x[..np]).unwrap();
    let r = sys.trajectory.at(common::T_STATE);
    let xc = x[np..].to_vec();
    let mut dstate = vec![0.0; xc.len()];
    c.bench_function("control_step/paper", |b| {
        b.iter(|| {
            let out = sys.controller.control(black_box(common::T_STATE), black_box(&kin), black_box(&r), black_box(&xc), &mut dstate);
            black_box(out)
        })
    });
    let AnyController::Adaptive(adaptive) = &mut sys.controller else { panic!("the reference controller is the adaptive one") };
    let mut stages = FactoredStages::new(adaptive.network().map_or(0, |n| n.nodes()));
    adaptive.control_factored(&kin, &r, &xc, &mut dstate, &mut stages, 0, &[0.0; 4]);
    c.bench_function("control_step/paper_factored_stage", |b| {
        b.iter(|| {
            let out = adaptive.control_factored(black_box(&kin), black_box(&r), black_box(&xc), &mut dstate, &mut stages, 1, &[5e-4, 0.0, 0.0, 0.0]);
            black_box(out)
        })
    });
}

criterion_group! {
    name = benches;
    config = common::criterion();
    targets = bench
}
criterion_main!(benches);
