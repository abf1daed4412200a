//! Eq. (19) on SE(3) with the exact model, no network and the exact object
//! model (docs/spatial-cooperation.md#the-controller): the computed-torque
//! check. Started on the path, the box follows the quintic move to RK4's
//! error (falling 16× when the step halves: the continuous closed loop
//! tracks exactly) and each grasp applies the wrench asked of it; with every mass and
//! inertia of the controller's model divided by 1.3 it does not (the check can fail).

mod support;

use dualarm_coop::closed_loop::CoopLoop;
use dualarm_coop::control::{CoopController, Gains};
use dualarm_coop::CoopModel;

/// Largest position error (m), orientation error (rad) and grasp-wrench
/// error against F^d (N, N m) over the 2 s move and 0.5 s of hold, RK4 with step `dt`.
fn track(nominal: CoopModel, squeeze: f64, dt: f64) -> (f64, f64, f64) {
    let (_, chain, mut x) = support::chain();
    let posture = support::posture(&x);
    let gains = Gains { squeeze, ..Gains::default() };
    let controller = CoopController::new(nominal, gains, [&posture[0], &posture[1]]);
    let mut run = CoopLoop::new(chain, Some((controller, support::path(2.0))));
    let mut t = 0.0;
    let (mut ep, mut er, mut ew) = (0.0_f64, 0.0_f64, 0.0_f64);
    for _ in 0..(2.5 / dt).round() as usize {
        run.step(t, &mut x, dt).unwrap();
        let c = &run.control;
        ep = ep.max(c.e.fixed_rows::<3>(0).norm());
        er = er.max(c.e.fixed_rows::<3>(3).norm());
        for i in 0..2 {
            ew = ew.max((run.plant.wrench[i] - c.wrench_d[i]).norm());
        }
        t += dt;
    }
    (ep, er, ew)
}

#[test]
fn with_the_exact_model_the_box_tracks_the_se3_move_to_rk4s_error() {
    let (ep, er, ew) = track(support::model(), 20.0, 1e-3);
    println!("exact model, RK4 1 ms: position error {ep:.2e} m, orientation {er:.2e} rad, wrench vs F^d {ew:.2e}");
    assert!(ep < 1e-11 && er < 1e-10, "{ep:e} m, {er:e} rad");
    assert!(ew < 1e-6, "{ew:e}");
    let (ep2, er2, ew2) = track(support::model(), 20.0, 5e-4);
    println!("exact model, RK4 0.5 ms: position error {ep2:.2e} m, orientation {er2:.2e} rad, wrench vs F^d {ew2:.2e}");
    for (a, b) in [(ep, ep2), (er, er2), (ew, ew2)] {
        assert!((10.0..26.0).contains(&(a / b)), "halving the step divides the error by {} (expected 16: RK4's error, not the controller's)", a / b);
    }
}

#[test]
fn with_masses_divided_by_1_3_the_same_controller_does_not() {
    let nominal = support::model().scaled(1.0 / 1.3).unwrap();
    let (ep, er, ew) = track(nominal, 20.0, 1e-3);
    println!("masses / 1.3: position error {ep:.2e} m, orientation {er:.2e} rad, wrench vs F^d {ew:.2e}");
    assert!(ep > 1e-4, "{ep:e}");
}
