//! The whole reference scenario: 3 s simulated, RK4 at 1 ms, the controller at
//! every stage, every step's sample kept in memory (`Recorder::with_capacity`),
//! then its `Summary` (issue 16's first row, goal ≤ 1.0 µs per step, 3 ms per
//! run). And the same scenario with the sampled controller at 1 kHz
//! (`controller.rate = 1000`, the plant's RK4 at 1 ms under the held torque,
//! one control evaluation per period; issue 16's second row, goal ≤ 0.5 µs
//! per step, 1.5 ms per run).

use criterion::{criterion_group, criterion_main, Criterion};
use dualarm::Scenario;
use std::hint::black_box;

mod common;

fn bench(c: &mut Criterion<common::Clock>) {
    let ex = Scenario::default().build().unwrap();
    let mut group = c.benchmark_group("reference_run");
    group.sample_size(50);
    group.bench_function("paper_3s_dt1ms", |b| b.iter(|| black_box(common::run_recorded(&ex))));
    let mut sc = Scenario::default();
    sc.controller.rate = Some(1000.0);
    let sampled = sc.build().unwrap();
    group.bench_function("paper_3s_sampled_1khz", |b| b.iter(|| black_box(common::run_recorded(&sampled))));
    group.finish();
}

criterion_group! {
    name = benches;
    config = common::criterion();
    targets = bench
}
criterion_main!(benches);
