//! One closed-loop RK4 step of the reference loop from a state on its path,
//! four evaluations of plant + controller over the 308-long state: with the
//! stepper `Experiment::run` takes for it (`FactoredRk4`, Ŵ in factored form),
//! and with the plain `Rk4` over the whole state (what a loop of one's own gets).

use criterion::{criterion_group, criterion_main, BatchSize, Criterion};
use dualarm::experiment::FactoredRk4;
use dualarm::sim::rk4::Rk4;
use std::hint::black_box;

mod common;

fn bench(c: &mut Criterion<common::Clock>) {
    let (ex, x) = common::reference_state();
    let mut sys = ex.system.clone();
    let mut rk = FactoredRk4::new(&sys).expect("the reference controller's weight rate is rank one");
    let mut xs = x.clone();
    c.bench_function("closed_loop/rk4_step", |b| {
        b.iter_batched_ref(
            || xs.clone(),
            |xs| {
                rk.step_observed(&mut sys, black_box(common::T_STATE), xs, black_box(ex.dt), &mut ()).unwrap();
            },
            BatchSize::SmallInput,
        )
    });
    // also the step in place, repeated from the same start (no clone in the timing)
    c.bench_function("closed_loop/rk4_step_in_place", |b| {
        b.iter(|| {
            xs.copy_from_slice(&x);
            rk.step_observed(&mut sys, black_box(common::T_STATE), &mut xs, black_box(ex.dt), &mut ()).unwrap();
            black_box(&xs);
        })
    });
    let mut full = Rk4::new(x.len());
    c.bench_function("closed_loop/rk4_step_full_state", |b| {
        b.iter(|| {
            xs.copy_from_slice(&x);
            full.step(&mut sys, black_box(common::T_STATE), &mut xs, black_box(ex.dt)).unwrap();
            black_box(&xs);
        })
    });
}

criterion_group! {
    name = benches;
    config = common::criterion();
    targets = bench
}
criterion_main!(benches);
