//! The rigid-grasp plant: agreement with the independent 9-coordinate
//! Lagrange-multiplier formulation, energy conservation when passive, RK4's
//! fourth order, the reference scenario's mirror symmetry, and its initial
//! joint angles.

use dualarm::experiment::Loop;
use dualarm::plant::constrained::constrained_dynamics;
use dualarm::plant::rigid::{paper_wrench, RigidGrasp};
use dualarm::plant::Plant;
use dualarm::scenario::ControllerKind;
use dualarm::sim::{simulate, System};
use dualarm::Scenario;
use nalgebra::{Vector3, Vector6};
use proptest::prelude::*;

fn plant() -> RigidGrasp {
    RigidGrasp::new(Scenario::default().dual_arm().unwrap(), 1e-3)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn reduced_dynamics_agrees_with_lagrange_multipliers(
        x in 0.45f64..1.25, y in 1.3f64..1.95, th in -0.2f64..0.5,
        z_dot in proptest::array::uniform3(-1.5f64..1.5),
        tau in proptest::array::uniform6(-40.0f64..40.0),
    ) {
        let p = plant();
        let kin = p.kinematics(&Vector3::new(x, y, th), &Vector3::from(z_dot));
        prop_assume!(kin.is_ok(), "not a graspable pose");
        let kin = kin.unwrap();
        let tau = Vector6::from(tau);
        let (z_ddot, w) = p.forward_dynamics(&kin, &tau);
        let (z_ddot2, w2) = constrained_dynamics(p.model(), &kin, &tau);
        prop_assert!((z_ddot - z_ddot2).norm() < 1e-9 * (1.0 + z_ddot.norm()), "z̈ {z_ddot} vs {z_ddot2}");
        for i in 0..2 {
            prop_assert!((w[i] - w2[i]).norm() < 1e-9 * (1.0 + w[i].norm()), "w{i} {} vs {}", w[i], w2[i]);
        }
        // the object's Newton–Euler equation closes with the contact wrenches
        let obj = &p.model().object;
        let mut sum = Vector3::zeros();
        for i in 0..2 {
            sum += p.model().grasp.contact_map(i, dualarm::linalg::SinCos::of(th)).transpose() * w[i];
        }
        prop_assert!((obj.mass_matrix() * z_ddot + obj.gravity_wrench() - sum).norm() < 1e-9 * (1.0 + sum.norm()));
        // the paper's E maps (f, λ) to the resultant when the moments vanish
        let mut f = nalgebra::Vector4::zeros();
        let mut moments = 0.0;
        for i in 0..2 {
            let c = paper_wrench(i, dualarm::linalg::SinCos::of(th), &w[i]);
            f[2 * i] = c.f;
            f[2 * i + 1] = c.lambda;
            moments += c.n;
        }
        let fz = p.model().grasp.grasp_matrix(dualarm::linalg::SinCos::of(th)) * f + Vector3::new(0.0, 0.0, moments);
        prop_assert!((fz - sum).norm() < 1e-9 * (1.0 + sum.norm()));
    }
}

fn passive_experiment(dt: f64, duration: f64) -> dualarm::Experiment {
    let mut sc = Scenario::default();
    sc.controller.kind = ControllerKind::Passive;
    sc.sim.dt = Some(dt);
    sc.sim.duration = duration;
    sc.build().unwrap()
}

fn final_state(dt: f64, duration: f64) -> Vec<f64> {
    let mut ex = passive_experiment(dt, duration);
    let mut x = ex.x0.clone();
    simulate(&mut ex.system, &mut x, 0.0, ex.dt, ex.steps, &mut ()).unwrap();
    x
}

#[test]
fn passive_energy_is_conserved() {
    let mut ex = passive_experiment(1e-4, 0.3);
    let e0 = ex.system.plant.energy(&ex.x0).unwrap();
    let mut worst: f64 = 0.0;
    let mut obs = |_t: f64, x: &[f64], s: &Loop| {
        let e = s.plant.energy(x).unwrap();
        worst = worst.max(((e - e0) / e0).abs());
    };
    let mut x = ex.x0.clone();
    simulate(&mut ex.system, &mut x, 0.0, ex.dt, ex.steps, &mut obs).unwrap();
    let e_end = ex.system.plant.energy(&x).unwrap();
    worst = worst.max(((e_end - e0) / e0).abs());
    println!("passive 0.3 s at dt = 1e-4: energy {e0:.6} J, max relative drift {worst:.3e}; object fell {:.4} m", ex.x0[1] - x[1]);
    assert!(ex.x0[1] - x[1] > 0.05, "the object should fall");
    assert!(worst < 1e-6, "relative energy drift {worst:e}");
}

#[test]
fn rk4_is_fourth_order() {
    // a passive fall from rest over 0.5 s; the reference solution at dt = 1e-4
    let reference = final_state(1e-4, 0.5);
    let err = |dt: f64| {
        let x = final_state(dt, 0.5);
        (0..6).map(|i| (x[i] - reference[i]).abs()).fold(0.0, f64::max)
    };
    let (e1, e2, e3) = (err(1e-2), err(5e-3), err(2.5e-3));
    let (r1, r2) = (e1 / e2, e2 / e3);
    println!("RK4 errors {e1:.3e} {e2:.3e} {e3:.3e}, ratios {r1:.2} {r2:.2}");
    assert!((12.0..20.0).contains(&r1) && (12.0..20.0).contains(&r2), "ratios {r1} {r2}");
}

#[test]
fn passive_fall_keeps_mirror_symmetry() {
    let mut ex = passive_experiment(1e-3, 0.5);
    let mut worst: f64 = 0.0;
    let mut obs = |_t: f64, x: &[f64], s: &Loop| {
        worst = worst.max((x[0] - 0.54).abs()).max(x[2].abs());
        // mirrored joints: q_21 = π − q_11, q_22 = −q_12, q_23 = −q_13
        // (angles compared modulo 2π: the inverse kinematics returns atan2's branch)
        let q = s.outputs().unwrap().kin.q();
        let wrap = |a: f64| (a + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI;
        worst = worst.max(wrap(q[1].x - (std::f64::consts::PI - q[0].x)).abs()).max(wrap(q[1].y + q[0].y).abs()).max(wrap(q[1].z + q[0].z).abs());
    };
    let mut x = ex.x0.clone();
    simulate(&mut ex.system, &mut x, 0.0, ex.dt, ex.steps, &mut obs).unwrap();
    println!("mirror symmetry: max deviation {worst:.3e}; y fell to {:.4}", x[1]);
    assert!(x[1] < 1.3);
    assert!(worst < 1e-9, "symmetry broken by {worst:e}");
}

#[test]
fn initial_joint_angles_match_model_md() {
    let ex = passive_experiment(1e-3, 0.01);
    let mut sys = ex.system.clone();
    let mut dx = vec![0.0; sys.dim()];
    sys.derivative(0.0, &ex.x0, &mut dx).unwrap();
    let q = sys.outputs().unwrap().kin.q();
    let want = [[2.96972, -2.40377, -0.56594], [0.17187, 2.40377, 0.56594]];
    for i in 0..2 {
        for k in 0..3 {
            assert!((q[i][k] - want[i][k]).abs() < 1e-5, "q{}{} = {} vs {}", i + 1, k + 1, q[i][k], want[i][k]);
        }
    }
}

#[test]
fn unreachable_pose_is_an_error_not_a_panic() {
    let mut sc = Scenario::default();
    sc.sim.initial_offset = [5.0, 0.0, 0.0];
    let err = sc.build().unwrap_err().to_string();
    println!("{err}");
    assert!(err.contains("arm 1") && err.contains("reach"), "{err}");
    let mut sc = Scenario::default();
    sc.arms.left.links.pop();
    let err = sc.build().unwrap_err().to_string();
    assert!(err.contains("arms.left.links") && err.contains("exactly 3"), "{err}");
}

/// A controller of one's own that reads the joint angles of its measurement.
struct ReadsJointAngles {
    model: dualarm::model::DualArm,
    worst: f64,
    calls: usize,
}

impl dualarm::Controller for ReadsJointAngles {
    fn state_dim(&self) -> usize {
        0
    }
    fn initial_state(&self, _x: &mut [f64]) {}
    fn control(&mut self, _t: f64, kin: &dualarm::GraspKinematics, _r: &dualarm::Reference, _s: &[f64], _d: &mut [f64]) -> dualarm::ControlOutputs {
        let want = self.model.joint_angles(&kin.z).unwrap();
        let q = kin.q();
        for i in 0..2 {
            self.worst = self.worst.max((q[i] - want[i]).abs().max());
        }
        self.calls += 1;
        dualarm::ControlOutputs::default()
    }
    fn project_state(&self, _state: &mut [f64]) {}
}

#[test]
fn a_user_controller_reads_the_joint_angles_of_its_measurement() {
    let ex = passive_experiment(1e-3, 0.2);
    let c = ReadsJointAngles { model: ex.model.clone(), worst: f64::NAN, calls: 0 };
    let mut lp = dualarm::ClosedLoop::new(ex.system.plant.clone(), c, ex.system.trajectory);
    let mut x = lp.initial_state(&ex.start_pose()).unwrap();
    simulate(&mut lp, &mut x, 0.0, ex.dt, ex.steps, &mut ()).unwrap();
    let c = &lp.controller;
    assert_eq!(c.calls, 4 * ex.steps + 1, "every RK4 stage and the end");
    // NaN (the joint angles unfilled) would leave `worst` NaN: f64::max ignores NaN only on one side
    assert_eq!(c.worst, 0.0, "kin.q() is the inverse kinematics of kin.z, bit for bit");
}
