//! The `optimal` squeeze: its solver alone (a feasible problem, and an
//! infeasible one under a force cap, which also walks the pairs of lines), and
//! the paper controller's step with `squeeze = "optimal"` on the pad plant at a
//! state of the reference path (the solver plus the rigid-grasp prediction).
//! Goal: the solver well under 1 µs. Timed by the benches' common clock
//! (thread CPU time unless `DUALARM_BENCH_CLOCK=wall`).

use criterion::{criterion_group, criterion_main, Criterion};
use dualarm::control::grasp_force_optimization::{optimal_internal_wrench, PadCones};
use dualarm::control::squeeze::Squeeze;
use dualarm::control::Controller;
use dualarm::plant::ContactWrench;
use dualarm::scenario::PlantKind;
use dualarm::sim::rk4::Rk4;
use dualarm::Scenario;
use std::hint::black_box;

mod common;

fn bench(c: &mut Criterion<common::Clock>) {
    let p = [ContactWrench { f: 3.0, lambda: -6.2, n: 1.4 }, ContactWrench { f: -2.0, lambda: -3.6, n: -1.1 }];
    let mut cones = PadCones {
        friction_slope: 0.8,
        moment_slope: 0.04,
        half_width: 0.05,
        width: 0.3,
        offset_difference: 0.0,
        min_normal_force: 10.0,
        max_normal_force: f64::INFINITY,
    };
    c.bench_function("grasp_force_optimization/feasible", |b| b.iter(|| optimal_internal_wrench(black_box(&p), black_box(&cones))));
    cones.max_normal_force = 10.0;
    c.bench_function("grasp_force_optimization/infeasible", |b| b.iter(|| optimal_internal_wrench(black_box(&p), black_box(&cones))));

    let mut sc = Scenario::default();
    sc.plant.kind = PlantKind::Friction;
    sc.sim.dt = Some(1e-4);
    sc.controller.squeeze = Squeeze::Optimal;
    let ex = sc.build().expect("the pad scenario builds");
    let mut sys = ex.system.clone();
    let mut x = ex.x0.clone();
    let mut rk = Rk4::new(x.len());
    for k in 0..2000 {
        rk.step(&mut sys, k as f64 * ex.dt, &mut x, ex.dt).expect("the run does not fail");
    }
    let t = 0.2;
    let np = sys.plant_dim();
    let kin = dualarm::GraspKinematics::measured(&sys.plant, t, &x[..np]).unwrap();
    let r = sys.trajectory.at(t);
    let xc = x[np..].to_vec();
    let mut dstate = vec![0.0; xc.len()];
    c.bench_function("control_step/paper_optimal_squeeze", |b| {
        b.iter(|| {
            let out = sys.controller.control(black_box(t), black_box(&kin), black_box(&r), black_box(&xc), &mut dstate);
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
