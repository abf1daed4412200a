//! Writing a run against simulating it (issue 25, item 2): the reference run
//! simulated with its 3001 samples kept in memory, and the same 3001 samples
//! written as `timeseries.csv` (formatting, the digest, the file's writes and
//! its `sync_all`), and the same values through std's `Display` (the
//! formatting before this writer). Goal: writing ≤ 0.5 × simulating.

use criterion::{criterion_group, criterion_main, Criterion};
use dualarm::record::Recorder;
use dualarm::Scenario;
use dualarm_io::run_folder::TimeseriesWriter;
use std::hint::black_box;

#[path = "../../dualarm/benches/common/mod.rs"]
mod common;

fn bench(c: &mut Criterion<common::Clock>) {
    let ex = Scenario::default().build().unwrap();
    let mut group = c.benchmark_group("write_run");
    group.sample_size(30);
    group.bench_function("simulate_reference_3s", |b| b.iter(|| black_box(common::run_recorded(&ex))));
    let mut rec = Recorder::with_capacity(ex.steps + 1);
    ex.clone().run(&mut rec).unwrap();
    let dir = std::env::temp_dir().join(format!("dualarm-write-run-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("timeseries.csv");
    let step = ex.control_period();
    group.bench_function("write_reference_3001_rows", |b| {
        b.iter(|| {
            let mut w = TimeseriesWriter::create(&path, Some(step)).unwrap();
            for s in &rec.samples {
                w.write(s).unwrap();
            }
            black_box(w.finish().unwrap())
        })
    });
    // the same values formatted as before this writer (std's Display, one
    // `write!` per value into one buffer, no file): the formatter's share
    group.bench_function("format_reference_3001_rows_std_display", |b| {
        let mut buf = Vec::with_capacity(1 << 22);
        b.iter(|| {
            use std::io::Write;
            buf.clear();
            for s in &rec.samples {
                for v in s.0.iter() {
                    write!(buf, "{v},").unwrap();
                }
                buf.push(b'\n');
            }
            black_box(buf.len())
        })
    });
    group.finish();
    let _ = std::fs::remove_dir_all(&dir);
}

criterion_group! {
    name = benches;
    config = common::criterion();
    targets = bench
}
criterion_main!(benches);
