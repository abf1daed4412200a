//! One arm's terms as the cooperative model reads them (`arm.rs`): the grasp
//! frame's Jacobian and `J̇(q, q̇) y` against `dualarm-spatial`'s own
//! (`frame_jacobian`, `frame_jacobian_time_variation_times_v`) and against
//! finite differences of the Jacobian along q̇.

mod support;

use dualarm_coop::arm::{dynamics, frame_kinematics, jacobian_dot_times};
use dualarm_spatial::{frame_jacobian, frame_jacobian_time_variation_times_v, Data, Reference};

#[test]
fn the_grasp_frames_jacobian_and_its_rate_agree_with_the_spatial_crate_and_finite_differences() {
    let model = support::model();
    let (arm, frame) = (&model.arms[1], model.grasp_frames[1]);
    let mut data = Data::new(arm);
    let q = [0.3, -0.5, 0.2, -2.0, 0.4, 1.7, -0.6];
    let v = [0.5, -0.3, 0.8, 0.2, -0.7, 0.4, 1.1];
    let y = [-0.2, 0.6, 0.1, -0.4, 0.9, -0.5, 0.3];
    let jacobian = |q: &[f64], data: &mut Data| {
        dynamics(arm, data, q, &v);
        frame_kinematics(arm, data, frame, &v)
    };
    let k = jacobian(&q, &mut data);
    let reference = frame_jacobian(arm, &mut data, &q, frame, Reference::LocalWorldAligned).clone();
    let dj = (0..6).flat_map(|r| (0..7).map(move |c| (r, c))).map(|(r, c)| (k.jacobian[(r, c)] - reference[(r, c)]).abs()).fold(0.0, f64::max);
    assert!(dj < 1e-15, "{dj:e}");
    dynamics(arm, &mut data, &q, &v);
    let ours = jacobian_dot_times(arm, &data, frame, &v, &v);
    let theirs = frame_jacobian_time_variation_times_v(arm, &mut data, &q, &v, frame, Reference::LocalWorldAligned).to_vector();
    assert!((ours - theirs).norm() < 1e-13 * (1.0 + theirs.norm()), "{ours} vs {theirs}");
    // J̇ y for y ≠ v: central differences of J along v
    dynamics(arm, &mut data, &q, &v);
    let ours = jacobian_dot_times(arm, &data, frame, &v, &y);
    let h = 1e-6;
    let shifted = |s: f64| -> Vec<f64> { q.iter().zip(&v).map(|(a, b)| a + s * b).collect() };
    let (jp, jm) = (jacobian(&shifted(h), &mut data).jacobian, jacobian(&shifted(-h), &mut data).jacobian);
    let ys = dualarm_coop::dense::joint_vec(&y);
    let fd = (jp * ys - jm * ys) / (2.0 * h);
    assert!((ours - fd).norm() < 1e-7 * (1.0 + fd.norm()), "{ours} vs {fd}");
}
