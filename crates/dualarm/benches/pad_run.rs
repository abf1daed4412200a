//! The pad plant's reference run (issue 16's third row): the reference
//! scenario on `plant.kind = "friction"` with `controller.squeeze = "auto"`,
//! 3 s simulated, every step's sample kept, then its `Summary`; once with RK4
//! at 1e-4 s (its stability bound forces it), with ROS2
//! (`sim.integrator = "ros2"`) at the steps of docs/benchmarks.md, and with
//! ROSW (`sim.integrator = "rosw"`, samples every 1e-3 s, its sub-steps chosen
//! by its error estimate: within 1e-6 m of RK4 at 1e-5 s, tests/rosw_accuracy.rs).
//! Goal: ≤ 10 ms per run.

use criterion::{criterion_group, criterion_main, Criterion};
use dualarm::sim::Integrator;
use std::hint::black_box;

mod common;

fn bench(c: &mut Criterion<common::Clock>) {
    let mut group = c.benchmark_group("pad_run");
    group.sample_size(10);
    let cases = [
        ("auto_3s_rk4_dt1e-4", Integrator::Rk4, 1e-4),
        ("auto_3s_ros2_dt1e-3", Integrator::Ros2, 1e-3),
        ("auto_3s_ros2_dt5e-4", Integrator::Ros2, 5e-4),
        ("auto_3s_rosw_dt1e-3", Integrator::Rosw, 1e-3),
    ];
    for (name, integrator, dt) in cases {
        let mut sc = common::pad_scenario();
        sc.sim.integrator = integrator;
        sc.sim.dt = Some(dt);
        let ex = sc.build().expect("the pad reference builds");
        group.bench_function(name, |b| b.iter(|| black_box(common::run_recorded(&ex))));
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = common::criterion();
    targets = bench
}
criterion_main!(benches);
