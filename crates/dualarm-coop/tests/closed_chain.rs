//! The rigid-grasp plant of two Pandas holding a 2 kg box
//! (docs/spatial-cooperation.md#the-closed-chain-plant): the closure stays
//! at rounding level under the projection (and drifts without it), the
//! passive chain conserves energy to RK4's order, and torques computed to
//! hold the box still (from the arms and the box separately) give zero
//! acceleration and the grasp wrenches they were computed for.

mod support;

use dualarm_coop::arm::{dynamics, frame_kinematics};
use dualarm_coop::closed_loop::CoopLoop;
use dualarm_coop::dense::JointVec;
use dualarm_coop::grasp::{distribute, grasp_line, squeeze_and_twist};
use dualarm_spatial::Data;
use nalgebra::Vector6;

/// The largest closure residual (m and rad, as one 6-vector's norm) of a passive run.
fn passive_residual(projection: bool, seconds: f64) -> f64 {
    let (_, chain, mut x) = support::chain();
    let mut run = CoopLoop::new(chain, None);
    run.projection = projection;
    let (dt, mut t, mut worst) = (1e-3, 0.0, 0.0_f64);
    for _ in 0..(seconds / dt).round() as usize {
        worst = worst.max(run.step(t, &mut x, dt).unwrap().norm());
        t += dt;
    }
    worst
}

#[test]
fn the_closure_stays_at_rounding_level_over_ten_seconds_of_passive_fall() {
    let projected = passive_residual(true, 10.0);
    println!("closure residual over 10 s, RK4 1 ms, projected: {projected:.2e}");
    assert!(projected < 1e-13, "{projected:e}");
}

#[test]
fn without_the_projection_the_closure_drifts() {
    // the test above can fail: RK4 alone leaves the closure 1e-6 off within 2 s
    let drift = passive_residual(false, 2.0);
    println!("closure residual over 2 s, RK4 1 ms, not projected: {drift:.2e}");
    assert!(drift > 1e-7, "{drift:e}");
}

#[test]
fn the_passive_chain_conserves_energy_to_fourth_order() {
    let (_, chain, x0) = support::chain();
    let drift = |dt: f64| {
        let mut run = CoopLoop::new(chain.clone(), None);
        let mut x = x0.clone();
        let e0 = run.energy(&x);
        let (mut t, mut worst) = (0.0, 0.0_f64);
        for _ in 0..(1.0 / dt).round() as usize {
            run.step(t, &mut x, dt).unwrap();
            t += dt;
            worst = worst.max((run.energy(&x) - e0).abs());
        }
        worst
    };
    let d = [drift(2e-3), drift(1e-3), drift(5e-4)];
    println!("largest |E - E0| over 1 s of passive fall: {:.3e}, {:.3e}, {:.3e} J (h = 2, 1, 0.5 ms)", d[0], d[1], d[2]);
    for k in 0..2 {
        let ratio = d[k] / d[k + 1];
        assert!((12.0..24.0).contains(&ratio), "halving h divides the drift by {ratio} (expected 16, RK4): {d:?}");
    }
    assert!(d[1] < 1e-3, "{d:?}");
}

#[test]
fn torques_that_hold_the_box_still_give_no_motion_and_their_wrenches() {
    let (model, chain, x) = support::chain();
    let n = chain.nv();
    let (q, v) = x.split_at(n[0] + n[1]);
    let qs = [&q[..n[0]], &q[n[0]..]];
    let zero = [&v[..n[0]], &v[n[0]..]];
    // the box's weight, shared by G⁺, plus a 15 N squeeze
    let kin: Vec<_> = (0..2)
        .map(|i| {
            let mut data = Data::new(&model.arms[i]);
            let d = dynamics(&model.arms[i], &mut data, qs[i], zero[i]);
            (d, frame_kinematics(&model.arms[i], &data, model.grasp_frames[i], zero[i]))
        })
        .collect();
    let p_o = support::start_pose().translation;
    let r = [kin[0].1.placement.translation - p_o, kin[1].1.placement.translation - p_o];
    let weight = Vector6::new(0.0, 0.0, model.object[0] * 9.81, 0.0, 0.0, 0.0);
    let mut w = distribute(&r, &weight);
    let int = squeeze_and_twist(&grasp_line(&r), 15.0, 0.0);
    w[0] += int[0];
    w[1] += int[1];
    // τ_i = g_i(q) + J_iᵀ w_i: arm i pushes on the box with w_i
    let tau: [JointVec; 2] = [0, 1].map(|i| kin[i].0.bias + kin[i].1.jacobian.transpose() * w[i]);
    let mut data = chain.data();
    let mut dx = vec![0.0; x.len()];
    let mut out = Default::default();
    chain.derivative(&mut data, &x, &tau, &mut dx, &mut out).unwrap();
    let qdd = dx.iter().map(|a| a.abs()).fold(0.0, f64::max);
    let dw = (out.wrench[0] - w[0]).norm().max((out.wrench[1] - w[1]).norm());
    println!("held still: |q̈|∞ = {qdd:.2e} rad/s², wrench error {dw:.2e} N");
    assert!(qdd < 1e-9, "{dx:?}");
    assert!(dw < 1e-9, "{:?} vs {w:?}", out.wrench);
}

#[test]
fn carrying_the_box_on_either_arm_gives_the_same_dynamics() {
    // arm 1's wrench comes from the box's Newton–Euler equation, arm 2's from
    // the closure's multiplier: with the arms swapped the roles swap
    let (model, chain, mut x) = support::chain();
    let swapped_model = dualarm_coop::CoopModel::new(
        [model.arms[1].clone(), model.arms[0].clone()],
        [model.grasp_frames[1], model.grasp_frames[0]],
        model.object,
        [model.grasps[1], model.grasps[0]],
        model.gravity,
    )
    .unwrap();
    let swapped = dualarm_coop::ClosedChain::new(&swapped_model).unwrap();
    let [n1, n2] = chain.nv();
    let nq = n1 + n2;
    // some motion of arm 1 (arm 2's follows from the closure's projection) and some torque
    for k in 0..n1 {
        x[nq + k] = 0.3 * (k as f64 - 3.0) / 3.0;
    }
    let mut data = chain.data();
    chain.project(&mut data, &mut x, 1e-14, 3).unwrap();
    let swap = |z: &[f64], a: usize, b: usize| [&z[a..a + b], &z[..a], &z[a + b + a..], &z[a + b..a + b + a]].concat();
    let y = swap(&x, n1, n2);
    let tau = [JointVec::from_fn(|k, _| if k < n1 { 2.0 - k as f64 * 0.5 } else { 0.0 }), JointVec::from_fn(|k, _| if k < n2 { 0.1 * k as f64 } else { 0.0 })];
    let (mut dx, mut dy) = (vec![0.0; 2 * nq], vec![0.0; 2 * nq]);
    let (mut out, mut sout) = (Default::default(), Default::default());
    chain.derivative(&mut data, &x, &tau, &mut dx, &mut out).unwrap();
    let mut sdata = swapped.data();
    swapped.derivative(&mut sdata, &y, &[tau[1], tau[0]], &mut dy, &mut sout).unwrap();
    let dy_back = swap(&dy, n2, n1);
    let dq = dx.iter().zip(&dy_back).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    let dw = (out.wrench[0] - sout.wrench[1]).norm().max((out.wrench[1] - sout.wrench[0]).norm());
    println!("box on arm 1 vs on arm 2: |Δẋ|∞ {dq:.2e}, |Δw| {dw:.2e} N");
    assert!(x[nq + n1..].iter().any(|v| v.abs() > 1e-3), "arm 2 moves with arm 1");
    assert!(dq < 1e-9 && dw < 1e-9, "{dq:e} {dw:e}");
}
