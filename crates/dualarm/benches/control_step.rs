//! The paper controller's step, eq. (19) (`Controller::control` of the
//! reference scenario's `paper` controller, which writes the rates of all 300
//! weights) at a state on the reference path (issue 16's fourth row, goal
//! ≤ 100 ns); and the same evaluation as the continuous loop's RK4 makes it,
//! at a stage with the weights in factored form (`Controller::control_factored`).

use criterion::{criterion_group, criterion_main, Criterion};
use dualarm::control::Controller;
use dualarm::plant::Plant;
use dualarm::sim::Stage;
use std::hint::black_box;

mod common;

fn bench(c: &mut Criterion<common::Clock>) {
    let (ex, x) = common::reference_state();
    let mut sys = ex.system.clone();
    let np = sys.plant_dim();
    let kin = sys.plant.measure(common::T_STATE, &x[..np]).unwrap();
    let r = sys.trajectory.at(common::T_STATE);
    let xc = x[np..].to_vec();
    let mut dstate = vec![0.0; xc.len()];
    c.bench_function("control_step/paper", |b| {
        b.iter(|| {
            let out = sys.controller.control(black_box(common::T_STATE), black_box(&kin), black_box(&r), black_box(&xc), &mut dstate);
            black_box(out)
        })
    });
    sys.controller.control_factored(common::T_STATE, &kin, &r, &xc, &mut dstate, Stage { index: 0, shift: 0.0 });
    c.bench_function("control_step/paper_factored_stage", |b| {
        b.iter(|| {
            let out = sys.controller.control_factored(
                black_box(common::T_STATE),
                black_box(&kin),
                black_box(&r),
                black_box(&xc),
                &mut dstate,
                Stage { index: 1, shift: 5e-4 },
            );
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
