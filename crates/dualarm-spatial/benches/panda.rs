//! Per-call times on the Panda (example-robot-data's panda.urdf, chain
//! panda_link0 → panda_hand, 7 joints): RNEA, CRBA, ABA, one frame Jacobian,
//! the joint-torque regressor, and with `--features dynibo` the crates.io
//! crate dynibo 0.5.3 on the same chain in the same process
//! (docs/spatial.md#speed). `cargo bench -p dualarm-spatial --bench panda [--features dynibo]`.

#[path = "../tests/support/mod.rs"]
mod support;

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use dualarm_spatial::*;

/// A fixed state inside the limits (dynibo's bench rule: mid-range plus a
/// tenth of the range times a sine).
fn state(model: &Model) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let q = model
        .joints()
        .iter()
        .enumerate()
        .map(|(i, j)| {
            let (lo, hi) = (j.limits.lower, j.limits.upper);
            0.5 * (lo + hi) + 0.1 * (hi - lo) * (0.37 * (i + 1) as f64).sin()
        })
        .collect();
    let n = model.nv();
    let v = (0..n).map(|i| 0.4 * (0.23 * (i + 1) as f64).cos()).collect();
    let a = (0..n).map(|i| 0.3 * (0.41 * (i + 1) as f64).sin()).collect();
    (q, v, a)
}

fn panda() -> Model {
    Model::from_urdf_file(support::robot("panda_description/urdf/panda.urdf"), &UrdfOptions::chain(Some("panda_link0"), Some("panda_hand"))).unwrap()
}

fn ours(c: &mut Criterion) {
    let model = panda();
    let mut data = Data::new(&model);
    let (q, v, a) = state(&model);
    let tau = rnea(&model, &mut data, &q, &v, &a).as_slice().to_vec();
    let tip = model.tip_frame();
    let mut g = c.benchmark_group("panda");
    g.bench_function("rnea/ours", |b| b.iter(|| black_box(rnea(&model, &mut data, black_box(&q), black_box(&v), black_box(&a))[0])));
    g.bench_function("crba/ours", |b| b.iter(|| black_box(crba(&model, &mut data, black_box(&q))[(0, 0)])));
    g.bench_function("aba/ours", |b| b.iter(|| black_box(aba(&model, &mut data, black_box(&q), black_box(&v), black_box(&tau))[0])));
    g.bench_function("frame_jacobian/ours", |b| {
        b.iter(|| black_box(frame_jacobian(&model, &mut data, black_box(&q), tip, Reference::LocalWorldAligned)[(0, 0)]))
    });
    g.bench_function("regressor/ours", |b| {
        b.iter(|| black_box(joint_torque_regressor(&model, &mut data, black_box(&q), black_box(&v), black_box(&a))[(0, 0)]))
    });
    g.bench_function("nonlinear_effects/ours", |b| b.iter(|| black_box(nonlinear_effects(&model, &mut data, black_box(&q), black_box(&v))[0])));
    g.bench_function("forward_kinematics/ours", |b| {
        b.iter(|| {
            forward_kinematics(&model, &mut data, black_box(&q));
            black_box(data.placements[6].translation.x)
        })
    });
    g.finish();
    #[cfg(feature = "dynibo")]
    dynibo_peer::bench(c, &model, &q, &v, &a, &tau);
}

#[cfg(feature = "dynibo")]
mod dynibo_peer {
    //! dynibo loads the same chain written back as URDF by
    //! `export::to_urdf` (panda.urdf itself has a `<mimic>` finger, which
    //! dynibo refuses); its results are checked against ours first.
    use super::*;

    pub fn bench(c: &mut Criterion, model: &Model, q: &[f64], v: &[f64], a: &[f64], tau: &[f64]) {
        let path = std::env::temp_dir().join(format!("dualarm-spatial-bench-{}.urdf", std::process::id()));
        std::fs::write(&path, dualarm_spatial::export::to_urdf(model)).unwrap();
        let mut robot = dynibo::Robot::from_urdf(&path).unwrap();
        let _ = std::fs::remove_file(&path);
        let n = model.nv();
        assert_eq!(robot.joint_count(), n);
        let target = robot.link_id(&model.frames()[model.tip_frame()].name).unwrap();
        // dynibo's gravity is fixed at 9.80665 m/s² (ours: the model's, 9.81 from URDF options)
        let same_g = model.with_gravity(nalgebra::Vector3::new(0.0, 0.0, -9.80665)).unwrap();
        let mut data = Data::new(model);
        let (mut out, mut m, mut jac) = (vec![0.0; n], vec![0.0; n * n], vec![0.0; 6 * n]);
        // agreement with ours over 1000 states (printed for docs/spatial.md)
        let mut rng = support::chain::Rng(7);
        let mut worst = [0.0_f64; 4];
        let rel = |x: &[f64], y: &[f64]| {
            let s = y.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            x.iter().zip(y).fold(0.0_f64, |m, (p, r)| m.max((p - r).abs())) / s
        };
        for _ in 0..1000 {
            let qs: Vec<f64> = model.joints().iter().map(|j| rng.uniform(j.limits.lower, j.limits.upper)).collect();
            let (vs, as_, ts) = (rng.vector(n, -2.0, 2.0), rng.vector(n, -3.0, 3.0), rng.vector(n, -10.0, 10.0));
            robot.inverse_dynamics(&qs, &vs, &as_, &[], &mut out).unwrap();
            worst[0] = worst[0].max(rel(&out, rnea(&same_g, &mut data, &qs, &vs, &as_).as_slice()));
            robot.mass_matrix(&qs, &mut m).unwrap();
            worst[1] = worst[1].max(rel(&m, crba(model, &mut data, &qs).as_slice()));
            robot.forward_dynamics(&qs, &vs, &ts, &[], &mut out).unwrap();
            worst[2] = worst[2].max(rel(&out, aba(&same_g, &mut data, &qs, &vs, &ts).as_slice()));
            robot.jacobian(&qs, target, &mut jac).unwrap();
            let ours = frame_jacobian(model, &mut data, &qs, model.tip_frame(), Reference::LocalWorldAligned);
            // dynibo: world axes at the target's origin, angular rows first
            let swapped: Vec<f64> = (0..n).flat_map(|c| (0..6).map(move |r| (c, (r + 3) % 6))).map(|(c, r)| ours[(r, c)]).collect();
            worst[3] = worst[3].max(rel(&jac, &swapped));
        }
        println!(
            "dynibo vs ours (same gravity), 1000 random states: RNEA {:.1e}, mass matrix {:.1e}, ABA {:.1e}, Jacobian {:.1e} (max relative difference)",
            worst[0], worst[1], worst[2], worst[3]
        );
        let mut g = c.benchmark_group("panda");
        g.bench_function("rnea/dynibo", |b| b.iter(|| robot.inverse_dynamics(black_box(q), black_box(v), black_box(a), &[], black_box(&mut out)).unwrap()));
        g.bench_function("crba/dynibo", |b| b.iter(|| robot.mass_matrix(black_box(q), black_box(&mut m)).unwrap()));
        g.bench_function("aba/dynibo", |b| b.iter(|| robot.forward_dynamics(black_box(q), black_box(v), black_box(tau), &[], black_box(&mut out)).unwrap()));
        g.bench_function("frame_jacobian/dynibo", |b| b.iter(|| robot.jacobian(black_box(q), target, black_box(&mut jac)).unwrap()));
        g.finish();
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(std::time::Duration::from_secs(1)).measurement_time(std::time::Duration::from_secs(3));
    targets = ours
}
criterion_main!(benches);
