//! Identities the algorithms must satisfy, one property per test, on a
//! synthetic chain with every joint kind and unaligned axes (no URDF needed).

mod support;

use dualarm_spatial::*;
use nalgebra::{DMatrix, DVector, Vector3};
use support::chain::{synthetic, Rng};

const N: usize = 7;

fn state(rng: &mut Rng) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    (rng.vector(N, -2.0, 2.0), rng.vector(N, -2.0, 2.0), rng.vector(N, -3.0, 3.0))
}

fn rel(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().map(|x| x.abs()).fold(0.0, f64::max).max(1e-300);
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max) / scale
}

#[test]
fn mass_matrix_is_symmetric_positive_definite() {
    let model = synthetic(N, 1);
    let mut data = Data::new(&model);
    let mut rng = Rng(10);
    for _ in 0..200 {
        let (q, _, _) = state(&mut rng);
        let m = crba(&model, &mut data, &q).clone();
        assert!((&m - m.transpose()).abs().max() <= 1e-15 * m.abs().max());
        let eig = m.symmetric_eigenvalues();
        assert!(eig.min() > 0.0, "smallest eigenvalue {}", eig.min());
    }
}

#[test]
fn rnea_is_mass_matrix_times_acceleration_plus_bias() {
    let model = synthetic(N, 2);
    let mut data = Data::new(&model);
    let mut rng = Rng(11);
    for _ in 0..200 {
        let (q, v, a) = state(&mut rng);
        let m = crba(&model, &mut data, &q).clone();
        let nle = nonlinear_effects(&model, &mut data, &q, &v).clone();
        let tau = rnea(&model, &mut data, &q, &v, &a).clone();
        let expected = m * DVector::from_column_slice(&a) + nle;
        assert!(rel(tau.as_slice(), expected.as_slice()) < 1e-12);
    }
}

#[test]
fn aba_inverts_rnea() {
    let model = synthetic(N, 3);
    let mut data = Data::new(&model);
    let mut rng = Rng(12);
    for _ in 0..200 {
        let (q, v, a) = state(&mut rng);
        let tau = rnea(&model, &mut data, &q, &v, &a).clone();
        let ddq = aba(&model, &mut data, &q, &v, tau.as_slice());
        assert!(rel(ddq.as_slice(), &a) < 1e-10, "ABA(RNEA(a)) - a: {:e}", rel(ddq.as_slice(), &a));
    }
}

#[test]
fn regressor_times_parameters_is_rnea() {
    let model = synthetic(N, 4);
    let mut data = Data::new(&model);
    let pi: Vec<f64> = model.joints().iter().flat_map(|j| j.inertia.dynamic_parameters()).collect();
    let pi = DVector::from_vec(pi);
    let mut rng = Rng(13);
    for _ in 0..200 {
        let (q, v, a) = state(&mut rng);
        let y = joint_torque_regressor(&model, &mut data, &q, &v, &a).clone();
        let tau = rnea(&model, &mut data, &q, &v, &a).clone();
        assert!(rel((y * &pi).as_slice(), tau.as_slice()) < 1e-12);
    }
}

#[test]
fn body_regressor_gives_the_body_wrench() {
    let mut rng = Rng(14);
    for _ in 0..100 {
        let inertia = rng.inertia();
        let v = Motion::new(rng.vec3(-2.0, 2.0), rng.vec3(-2.0, 2.0));
        let a = Motion::new(rng.vec3(-2.0, 2.0), rng.vec3(-2.0, 2.0));
        let g = rng.vec3(-10.0, 10.0);
        let pi = nalgebra::SVector::<f64, 10>::from(inertia.dynamic_parameters());
        let f = inertia.apply(&a) + v.cross_force(&inertia.apply(&v));
        assert!(rel((body_regressor(&v, &a) * pi).as_slice(), f.to_vector().as_slice()) < 1e-13);
        let a_g = Motion::new(a.linear - g, a.angular);
        let f_g = inertia.apply(&a_g) + v.cross_force(&inertia.apply(&v));
        assert!(rel((rigid_body_regressor(&v, &a, &g) * pi).as_slice(), f_g.to_vector().as_slice()) < 1e-13);
        assert_eq!(Inertia::from_dynamic_parameters(&inertia.dynamic_parameters()), inertia);
    }
}

#[test]
fn kinetic_energy_is_half_v_m_v() {
    let model = synthetic(N, 5);
    let mut data = Data::new(&model);
    let mut rng = Rng(15);
    for _ in 0..100 {
        let (q, v, _) = state(&mut rng);
        let m = crba(&model, &mut data, &q).clone();
        let vv = DVector::from_column_slice(&v);
        let t = kinetic_energy(&model, &mut data, &q, &v);
        assert!((t - 0.5 * vv.dot(&(m * &vv))).abs() < 1e-12 * t.abs().max(1.0));
    }
}

#[test]
fn gravity_torques_are_the_gradient_of_potential_energy() {
    let model = synthetic(N, 6);
    let mut data = Data::new(&model);
    let mut rng = Rng(16);
    for _ in 0..20 {
        let (q, _, _) = state(&mut rng);
        let g = gravity(&model, &mut data, &q).clone();
        for i in 0..N {
            let h = 1e-6;
            let (mut qp, mut qm) = (q.clone(), q.clone());
            qp[i] += h;
            qm[i] -= h;
            let fd = (potential_energy(&model, &mut data, &qp) - potential_energy(&model, &mut data, &qm)) / (2.0 * h);
            assert!((fd - g[i]).abs() < 1e-7 * g.abs().max().max(1.0), "joint {i}: {fd} vs {}", g[i]);
        }
    }
}

/// The world twist of frame `f` from finite differences of its placement along `v`.
fn fd_twist(model: &Model, data: &mut Data, q: &[f64], v: &[f64], f: usize, h: f64) -> (Vector3<f64>, Vector3<f64>) {
    let at = |data: &mut Data, s: f64| {
        let qs: Vec<f64> = q.iter().zip(v).map(|(x, y)| x + s * y).collect();
        forward_kinematics(model, data, &qs);
        frame_placement(model, data, f)
    };
    let (p, m) = (at(data, h), at(data, -h));
    let c = at(data, 0.0);
    let p_dot = (p.translation - m.translation) / (2.0 * h);
    let r_dot = (p.rotation - m.rotation) / (2.0 * h);
    let w = r_dot * c.rotation.transpose();
    (p_dot, Vector3::new(w[(2, 1)] - w[(1, 2)], w[(0, 2)] - w[(2, 0)], w[(1, 0)] - w[(0, 1)]) * 0.5)
}

#[test]
fn frame_jacobian_matches_finite_differences_of_the_placement() {
    let model = synthetic(N, 7);
    let mut data = Data::new(&model);
    let tip = model.tip_frame();
    let mut rng = Rng(17);
    for _ in 0..50 {
        let (q, v, _) = state(&mut rng);
        let (p_dot, w) = fd_twist(&model, &mut data, &q, &v, tip, 1e-6);
        let j = frame_jacobian(&model, &mut data, &q, tip, Reference::LocalWorldAligned).clone();
        let twist = j * DVector::from_column_slice(&v);
        for k in 0..3 {
            assert!((twist[k] - p_dot[k]).abs() < 1e-7, "ṗ: {} vs {}", twist[k], p_dot[k]);
            assert!((twist[3 + k] - w[k]).abs() < 1e-7, "ω: {} vs {}", twist[3 + k], w[k]);
        }
        // the three references describe the same motion
        let local = frame_jacobian(&model, &mut data, &q, tip, Reference::Local).clone();
        let world = frame_jacobian(&model, &mut data, &q, tip, Reference::World).clone();
        let o_m_f = frame_placement(&model, &data, tip);
        for c in 0..N {
            let l = Motion::from_vector(&local.fixed_view::<6, 1>(0, c).into_owned());
            let wcol = Motion::from_vector(&world.fixed_view::<6, 1>(0, c).into_owned());
            assert!((o_m_f.act_motion(&l).to_vector() - wcol.to_vector()).abs().max() < 1e-13);
        }
        // and the frame velocity is J v
        forward_kinematics_motion(&model, &mut data, &q, &v, &[0.0; N]);
        let fv = frame_velocity(&model, &data, tip, Reference::LocalWorldAligned).to_vector();
        assert!((fv - &twist).abs().max() < 1e-12);
    }
}

#[test]
fn jacobian_time_variation_times_v_matches_finite_differences() {
    let model = synthetic(N, 8);
    let mut data = Data::new(&model);
    let tip = model.tip_frame();
    let mut rng = Rng(18);
    for _ in 0..50 {
        let (q, v, _) = state(&mut rng);
        for reference in [Reference::Local, Reference::World, Reference::LocalWorldAligned] {
            let h = 1e-6;
            let jac = |data: &mut Data, s: f64| -> DMatrix<f64> {
                let qs: Vec<f64> = q.iter().zip(&v).map(|(x, y)| x + s * y).collect();
                frame_jacobian(&model, data, &qs, tip, reference).clone()
            };
            let vv = DVector::from_column_slice(&v);
            let fd = (jac(&mut data, h) - jac(&mut data, -h)) / (2.0 * h) * &vv;
            let djv = frame_jacobian_time_variation_times_v(&model, &mut data, &q, &v, tip, reference).to_vector();
            assert!((djv - &fd).abs().max() < 1e-6 * fd.abs().max().max(1.0), "{reference:?}");
        }
    }
}

#[test]
fn moving_the_base_moves_the_frames_and_turns_gravity() {
    let model = synthetic(N, 9);
    let mut rng = Rng(19);
    let x = rng.placement();
    let moved = model.with_base_placement(x.compose(model.base_placement())).unwrap();
    let turned = moved.with_gravity(x.rotation * model.gravity()).unwrap();
    let (mut d0, mut d1, mut d2) = (Data::new(&model), Data::new(&moved), Data::new(&turned));
    for _ in 0..50 {
        let (q, v, a) = state(&mut rng);
        forward_kinematics(&model, &mut d0, &q);
        forward_kinematics(&moved, &mut d1, &q);
        let (f0, f1) = (frame_placement(&model, &d0, model.tip_frame()), frame_placement(&moved, &d1, model.tip_frame()));
        let f0_moved = x.compose(&f0);
        assert!((f0_moved.translation - f1.translation).abs().max() < 1e-13);
        assert!((f0_moved.rotation - f1.rotation).abs().max() < 1e-13);
        // gravity fixed in the world, base turned: the torques change; gravity turned with it: they do not
        let t0 = rnea(&model, &mut d0, &q, &v, &a).clone();
        let t2 = rnea(&turned, &mut d2, &q, &v, &a).clone();
        assert!(rel(t2.as_slice(), t0.as_slice()) < 1e-12);
        let dd0 = aba(&model, &mut d0, &q, &v, t0.as_slice()).clone();
        let dd2 = aba(&turned, &mut d2, &q, &v, t0.as_slice()).clone();
        assert!(rel(dd2.as_slice(), dd0.as_slice()) < 1e-10);
        let m0 = crba(&model, &mut d0, &q).clone();
        let m1 = crba(&moved, &mut d1, &q).clone();
        assert!((m0 - m1).abs().max() < 1e-12);
    }
}

/// `x' = (v, ABA(q, v, 0))` advanced by classical RK4 over `t_end`; returns |E(t_end) − E(0)|.
fn energy_drift(model: &Model, data: &mut Data, q0: &[f64], v0: &[f64], dt: f64, t_end: f64) -> f64 {
    let energy = |data: &mut Data, q: &[f64], v: &[f64]| kinetic_energy(model, data, q, v) + potential_energy(model, data, q);
    let zero = vec![0.0; N];
    let f = |data: &mut Data, q: &[f64], v: &[f64]| -> Vec<f64> { aba(model, data, q, v, &zero).as_slice().to_vec() };
    let (mut q, mut v) = (q0.to_vec(), v0.to_vec());
    let e0 = energy(data, &q, &v);
    let steps = (t_end / dt).round() as usize;
    let axpy = |x: &[f64], s: f64, y: &[f64]| -> Vec<f64> { x.iter().zip(y).map(|(a, b)| a + s * b).collect() };
    for _ in 0..steps {
        let (k1q, k1v) = (v.clone(), f(data, &q, &v));
        let (q2, v2) = (axpy(&q, dt / 2.0, &k1q), axpy(&v, dt / 2.0, &k1v));
        let (k2q, k2v) = (v2.clone(), f(data, &q2, &v2));
        let (q3, v3) = (axpy(&q, dt / 2.0, &k2q), axpy(&v, dt / 2.0, &k2v));
        let (k3q, k3v) = (v3.clone(), f(data, &q3, &v3));
        let (q4, v4) = (axpy(&q, dt, &k3q), axpy(&v, dt, &k3v));
        let (k4q, k4v) = (v4.clone(), f(data, &q4, &v4));
        for i in 0..N {
            q[i] += dt / 6.0 * (k1q[i] + 2.0 * k2q[i] + 2.0 * k3q[i] + k4q[i]);
            v[i] += dt / 6.0 * (k1v[i] + 2.0 * k2v[i] + 2.0 * k3v[i] + k4v[i]);
        }
    }
    (energy(data, &q, &v) - e0).abs()
}

#[test]
fn passive_arm_conserves_energy_at_rk4_order_four() {
    let model = synthetic(N, 20);
    let mut data = Data::new(&model);
    let mut rng = Rng(21);
    let (q0, v0) = (rng.vector(N, -1.0, 1.0), rng.vector(N, -1.0, 1.0));
    let drifts: Vec<f64> = [4e-3, 2e-3, 1e-3].iter().map(|&dt| energy_drift(&model, &mut data, &q0, &v0, dt, 0.4)).collect();
    for w in drifts.windows(2) {
        let ratio = w[0] / w[1];
        assert!((12.0..20.0).contains(&ratio), "energy drift {drifts:?}: ratio {ratio} when dt halves (order 4: 16)");
    }
}

#[test]
fn coriolis_times_the_velocity_is_rneas_bias_without_gravity() {
    let model = synthetic(N, 1);
    let mut data = Data::new(&model);
    let mut rng = Rng(41);
    for _ in 0..100 {
        let (q, v, _) = state(&mut rng);
        let c = coriolis_times(&model, &mut data, &q, &v, &v).clone();
        let g = gravity(&model, &mut data, &q).clone();
        let h = nonlinear_effects(&model, &mut data, &q, &v).clone();
        let sum = c + g;
        assert!(rel(sum.as_slice(), h.as_slice()) < 1e-13, "{sum} vs {h}");
    }
}

#[test]
fn mass_matrix_rate_minus_twice_coriolis_is_skew_symmetric() {
    let model = synthetic(N, 1);
    let mut data = Data::new(&model);
    let mut rng = Rng(42);
    for _ in 0..50 {
        let (q, v, _) = state(&mut rng);
        // Ṁ = dM/dq · q̇ by central differences along q̇
        let eps = 1e-6;
        let shifted = |s: f64| q.iter().zip(&v).map(|(a, b)| a + s * b).collect::<Vec<f64>>();
        let m_plus = crba(&model, &mut data, &shifted(eps)).clone();
        let m_minus = crba(&model, &mut data, &shifted(-eps)).clone();
        let m_dot = (m_plus - m_minus) / (2.0 * eps);
        let mut c = DMatrix::zeros(N, N);
        for k in 0..N {
            let e: Vec<f64> = (0..N).map(|j| if j == k { 1.0 } else { 0.0 }).collect();
            c.set_column(k, coriolis_times(&model, &mut data, &q, &v, &e));
        }
        let n = &m_dot - &c * 2.0;
        let scale = m_dot.abs().max().max(c.abs().max());
        assert!((&n + n.transpose()).abs().max() < 1e-8 * scale, "Ṁ − 2C + (Ṁ − 2C)ᵀ = {}", &n + n.transpose());
        // and C is linear in y: C(q, v) v from the columns
        let cv = &c * DVector::from_column_slice(&v);
        assert!(rel(cv.as_slice(), coriolis_times(&model, &mut data, &q, &v, &v).as_slice()) < 1e-13);
    }
}
