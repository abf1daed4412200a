//! The adaptive object model of eq. (19) on SE(3) (docs/spatial-cooperation.md#the-controller):
//! with the box's mass and inertia in the controller's model divided by 1.3
//! (the arms' exact), adapting π̂ = π(θ̂) tracks better than keeping it, and
//! the estimate stays physically consistent and moves toward the true mass.

mod support;

use dualarm_coop::closed_loop::CoopLoop;
use dualarm_coop::control::{CoopController, Gains};
use dualarm_coop::inertial::{consistency_margin, params_from_log_cholesky, uniform_box};

/// Largest position error (m) over the move and 0.5 s of hold, and the final π̂.
fn track(object_rate: f64) -> (f64, [f64; 10], f64) {
    let (model, chain, x0) = support::chain();
    let posture = support::posture(&x0);
    let nominal = model.with_object(uniform_box(2.0 / 1.3, support::SIZE)).unwrap();
    let gains = Gains { object_rate, ..Gains::default() };
    let controller = CoopController::new(nominal, gains, [&posture[0], &posture[1]]);
    let theta0 = controller.initial_theta().unwrap();
    let mut run = CoopLoop::new(chain, Some((controller, support::path(2.0))));
    let mut x = x0.clone();
    if run.state_dim() > x.len() {
        x.extend_from_slice(&theta0);
    }
    let (dt, mut t, mut ep, mut margin) = (1e-3, 0.0, 0.0_f64, f64::INFINITY);
    for _ in 0..2500 {
        run.step(t, &mut x, dt).unwrap();
        ep = ep.max(run.control.e.fixed_rows::<3>(0).norm());
        if x.len() > x0.len() {
            let theta: [f64; 10] = x[x0.len()..].try_into().unwrap();
            margin = margin.min(consistency_margin(&params_from_log_cholesky(&theta)));
        }
        t += dt;
    }
    let pi = if x.len() > x0.len() { params_from_log_cholesky(&x[x0.len()..].try_into().unwrap()) } else { uniform_box(2.0 / 1.3, support::SIZE) };
    (ep, pi, margin)
}

#[test]
fn adapting_the_object_model_tracks_better_than_keeping_a_wrong_one() {
    let (fixed, _, _) = track(0.0);
    let (adapted, pi, margin) = track(100.0);
    println!(
        "box model / 1.3: position error {fixed:.3e} m fixed, {adapted:.3e} m adapted (γ = 100); m̂ = {:.6} kg (true 2, start {:.6}), smallest pseudo-inertia eigenvalue {margin:.3e}",
        pi[0],
        2.0 / 1.3
    );
    assert!(adapted < 0.2 * fixed, "{adapted:e} vs {fixed:e}");
    assert!((pi[0] - 2.0).abs() < 0.1 * (2.0 - 2.0 / 1.3), "m̂ = {}", pi[0]);
    assert!(margin > 0.0);
}
