//! A sweep's scaling with the cores (issue 16's last row): 16 reference runs
//! (model.deviation from 0 to 0.5), each kept in memory and summarised,
//! handed out one at a time to 1 or 2 threads as `dualarm sweep --jobs J`
//! does. Wall-clock time (the point is the parallel speed-up); the
//! ratio of the two medians is the speed-up. Goal: ≥ 1.9× on 2 cores.

use criterion::{criterion_group, criterion_main, Criterion};
use dualarm::record::{Recorder, Summary};
use dualarm::Scenario;
use std::hint::black_box;
use std::sync::atomic::{AtomicUsize, Ordering};

const RUNS: usize = 16;

fn sweep(scenarios: &[Scenario], threads: usize) -> f64 {
    let next = AtomicUsize::new(0);
    let total = std::sync::Mutex::new(0.0);
    std::thread::scope(|s| {
        for _ in 0..threads {
            s.spawn(|| {
                let mut local = 0.0;
                // one record per thread, reused run after run: a fresh 1.5 MB
                // buffer per run is a fresh mapping, whose page faults the
                // threads of one process take in turn
                let mut rec = Recorder::with_capacity(0);
                loop {
                    let k = next.fetch_add(1, Ordering::Relaxed);
                    let Some(sc) = scenarios.get(k) else { break };
                    let mut ex = sc.build().unwrap();
                    rec.samples.clear();
                    rec.samples.reserve(ex.steps + 1);
                    ex.run(&mut rec).unwrap();
                    local += Summary::of(&rec.samples).max_abs_error[0];
                }
                *total.lock().unwrap() += local;
            });
        }
    });
    let t = *total.lock().unwrap();
    t
}

fn bench(c: &mut Criterion) {
    let scenarios: Vec<Scenario> = (0..RUNS)
        .map(|k| {
            let mut sc = Scenario::default();
            sc.model.deviation = 0.5 * k as f64 / (RUNS - 1) as f64;
            sc
        })
        .collect();
    let mut group = c.benchmark_group("sweep");
    group.sample_size(10);
    for threads in [1, 2] {
        group.bench_function(format!("reference_x{RUNS}_threads{threads}"), |b| b.iter(|| black_box(sweep(&scenarios, threads))));
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
