//! The rigid plant's derivative: `Plant::measure` (inverse kinematics, J_i,
//! A_i, Ȧ_i) followed by `Plant::derivative` (the reduced dynamics of Lemma 1
//! and the contact wrenches) at a state on the reference path, under the
//! controller's torques there.

use criterion::{criterion_group, criterion_main, Criterion};
use dualarm::control::Controller;
use dualarm::plant::{Plant, PlantOutputs};
use std::hint::black_box;

mod common;

fn bench(c: &mut Criterion<common::Clock>) {
    let (ex, x) = common::reference_state();
    let mut sys = ex.system.clone();
    let np = sys.plant_dim();
    let t = common::T_STATE;
    let kin = dualarm::GraspKinematics::measured(&sys.plant, t, &x[..np]).unwrap();
    let r = sys.trajectory.at(t);
    let mut dstate = vec![0.0; x.len() - np];
    let tau = sys.controller.control(t, &kin, &r, &x[np..], &mut dstate).tau;
    let xp = x[..np].to_vec();
    let mut dxp = vec![0.0; np];
    let mut out = PlantOutputs::default();
    let mut m = kin;
    c.bench_function("plant/measure+derivative", |b| {
        b.iter(|| {
            sys.plant.measure(black_box(t), black_box(&xp), &mut m).unwrap();
            sys.plant.derivative(t, &xp, &m, black_box(&tau), &mut dxp, &mut out).unwrap();
            black_box((&dxp, &out));
        })
    });
    c.bench_function("plant/measure", |b| b.iter(|| black_box(sys.plant.measure(black_box(t), black_box(&xp), &mut m).unwrap())));
    c.bench_function("plant/derivative", |b| {
        b.iter(|| {
            sys.plant.derivative(t, black_box(&xp), black_box(&kin), black_box(&tau), &mut dxp, &mut out).unwrap();
            black_box((&dxp, &out));
        })
    });
}

criterion_group! {
    name = benches;
    config = common::criterion();
    targets = bench
}
criterion_main!(benches);
