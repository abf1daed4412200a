//! Grasp identities on random object poses and feasible arm configurations:
//! Lemma 1 (Aᵀ J_Bᵀ = E), E E⁺ = I, internal forces in the null space of E,
//! the inverse kinematics, and q̇ = A ż, q̈ = A z̈ + Ȧ ż against differences.

use dualarm::model::GraspKinematics;
use dualarm::Scenario;
use nalgebra::{Matrix3, Vector3};
use proptest::prelude::*;

fn reference_pose() -> impl Strategy<Value = (Vector3<f64>, Vector3<f64>)> {
    // poses along and around the reference path, velocities of path size
    (0.45f64..1.25, 1.3f64..1.95, -0.2f64..0.5, proptest::array::uniform3(-1.0f64..1.0)).prop_map(|(x, y, th, v)| (Vector3::new(x, y, th), Vector3::from(v)))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn lemma_1_and_pseudo_inverse((z, z_dot) in reference_pose(), y1 in -0.2f64..0.2, y2 in -0.2f64..0.2) {
        let mut sc = Scenario::default();
        sc.grasp.offsets = [y1, y2];
        let model = sc.dual_arm().unwrap();
        let q = model.joint_angles(&z);
        prop_assume!(q.is_ok(), "not a graspable pose");
        let q = q.unwrap();
        let kin = GraspKinematics::new(&model, &z, &z_dot, q, 1e-3);
        prop_assume!(kin.is_ok(), "not a graspable pose");
        let kin = kin.unwrap();
        let e = model.grasp.grasp_matrix(dualarm::linalg::SinCos::of(z.z));
        let jbt = model.grasp.force_jacobian_t(dualarm::linalg::SinCos::of(z.z), &kin.j);
        let mut at = nalgebra::SMatrix::<f64, 3, 6>::zeros();
        at.fixed_view_mut::<3, 3>(0, 0).copy_from(&kin.a[0].transpose());
        at.fixed_view_mut::<3, 3>(0, 3).copy_from(&kin.a[1].transpose());
        prop_assert!((at * jbt - e).norm() < 1e-9, "Lemma 1: {}", at * jbt - e);
        let ep = model.grasp.grasp_matrix_pinv(dualarm::linalg::SinCos::of(z.z));
        prop_assert!((e * ep - Matrix3::identity()).norm() < 1e-12);
        prop_assert!((at * jbt * ep - Matrix3::identity()).norm() < 1e-9);
        let n = model.grasp.internal_force();
        prop_assert!((e * n).norm() < 1e-12);
        prop_assert!(n[0] > 0.0 && n[2] > 0.0);
        // inverse kinematics puts each tip on its contact
        for i in 0..2 {
            let tip = model.arms[i].tip_pose(&q[i]);
            prop_assert!((tip - model.grasp.tip_pose(i, &z, dualarm::linalg::SinCos::of(z.z))).norm() < 1e-12);
        }
    }

    #[test]
    fn a_maps_velocities_and_accelerations((z, z_dot) in reference_pose(), z_ddot in proptest::array::uniform3(-2.0f64..2.0)) {
        let model = Scenario::default().dual_arm().unwrap();
        let z_ddot = Vector3::from(z_ddot);
        let q = model.joint_angles(&z);
        prop_assume!(q.is_ok(), "not a graspable pose");
        let q = q.unwrap();
        // away from singular poses: near a folded elbow (q_2 → ±π) q(t)'s third
        // derivative grows like 1/sin³ q_2 and the central differences below lose
        // their accuracy, while A stays exact (found by CI at σ_min ≈ 0.03)
        let kin = GraspKinematics::new(&model, &z, &z_dot, q, 0.1);
        prop_assume!(kin.is_ok(), "not a graspable pose");
        let kin = kin.unwrap();
        // along z(t) = z + ż t + ½ z̈ t², q(t) by inverse kinematics
        let h = 1e-5;
        let at = |t: f64| model.joint_angles(&(z + z_dot * t + 0.5 * z_ddot * t * t)).unwrap();
        let (qp, qm) = (at(h), at(-h));
        for i in 0..2 {
            let q_dot_fd = (qp[i] - qm[i]) / (2.0 * h);
            prop_assert!((q_dot_fd - kin.q_dot[i]).norm() < 1e-6 * (1.0 + kin.q_dot[i].norm()));
            let q_ddot_fd = (qp[i] - 2.0 * q[i] + qm[i]) / (h * h);
            let q_ddot = kin.a[i] * z_ddot + kin.a_dot[i] * z_dot;
            prop_assert!((q_ddot_fd - q_ddot).norm() < 1e-3 * (1.0 + q_ddot.norm()), "arm {i}: {q_ddot_fd} vs {q_ddot}");
        }
    }
}
