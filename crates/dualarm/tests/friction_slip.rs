//! A passive object between two pads pressed with a force f: it slips under
//! gravity when the friction the pads can give, 2 μ f, is below its weight
//! M g, and is held above. The arms are made very heavy (10⁴ × the reference
//! masses) and driven by `τ_i = G_i(q_i) + J_iᵀ (f d_i + (0, M g / 2), 0)`:
//! their own gravity, the press f along the pad's normal d_i, and half the
//! object's weight, so the start is an equilibrium when the object is held and
//! the pads stand still (to well under the micrometre that changes a
//! 1e7 N/m contact's force by 10 N) while the object decides.

use dualarm::arm::Link;
use dualarm::closed_loop::ClosedLoop;
use dualarm::control::{ControlOutputs, Controller};
use dualarm::model::{DualArm, GraspKinematics};
use dualarm::plant::pad_law::PadLaw;
use dualarm::plant::pad_plant::PadPlant;
use dualarm::sim::simulate;
use dualarm::trajectory::Reference;
use dualarm::Scenario;
use nalgebra::{Vector3, Vector6};

/// Gravity compensation of the arms, a press of `force` N along each pad's
/// normal, and half the object's weight carried upward.
#[derive(Debug, Clone)]
struct Press {
    model: DualArm,
    force: f64,
}

impl Controller for Press {
    fn state_dim(&self) -> usize {
        0
    }
    fn initial_state(&self, _x: &mut [f64]) {}
    fn control(&mut self, _t: f64, kin: &GraspKinematics, _r: &Reference, _s: &[f64], _d: &mut [f64]) -> ControlOutputs {
        let mut tau = Vector6::zeros();
        for i in 0..2 {
            let arm = &self.model.arms[i];
            let phi = arm.tip_pose(&kin.q()[i]).z;
            let half_weight = 0.5 * self.model.object.mass() * self.model.object.gravity();
            let press = Vector3::new(self.force * phi.cos(), self.force * phi.sin() + half_weight, 0.0);
            let t = arm.gravity_torque(&kin.q()[i]) + kin.j[i].transpose() * press;
            tau.fixed_rows_mut::<3>(3 * i).copy_from(&t);
        }
        ControlOutputs { tau, ..Default::default() }
    }
    fn project_state(&self, _state: &mut [f64]) {}
}

const MU: f64 = 0.5;

/// The largest |slip| over 0.3 s with each pad pressed by `force` N.
fn max_slip(force: f64) -> f64 {
    let mut sc = Scenario::default();
    for arm in [&mut sc.arms.left, &mut sc.arms.right] {
        arm.links = arm.links.iter().map(|l| Link { mass: l.mass * 1e4, inertia: l.inertia * 1e4, ..*l }).collect();
    }
    let model = sc.dual_arm().unwrap();
    let pad = PadLaw { friction: MU, preload: force, ..PadLaw::default() };
    let plant = PadPlant::new(model.clone(), pad, 1e-3);
    let mut sys = ClosedLoop::new(plant, Press { model, force }, sc.quintic().unwrap());
    let mut x = sys.initial_state(&Vector3::from(sc.trajectory.start)).unwrap();
    let mut worst: f64 = 0.0;
    let mut obs = |_t: f64, _x: &[f64], s: &ClosedLoop<PadPlant, Press>| {
        let p = s.outputs().unwrap().plant;
        worst = worst.max(p.slip[0].abs()).max(p.slip[1].abs());
    };
    simulate(&mut sys, &mut x, 0.0, 1e-4, 3000, &mut obs).unwrap();
    worst
}

#[test]
fn slip_boundary_is_two_mu_f_equal_to_the_weight() {
    let weight = 1.0 * 9.8;
    let boundary = weight / (2.0 * MU);
    let (below, above) = (max_slip(0.95 * boundary), max_slip(1.05 * boundary));
    println!("pads pressed at 0.95 and 1.05 × M g / (2 μ) = {boundary} N: slip {below:.3e} m and {above:.3e} m");
    assert!(below > 1e-2, "with too little force the object must slip: {below}");
    assert!(above < 1e-4, "with enough force the object must be held: {above}");
    // bisection on the press force: held means less than 1 mm of slip in 0.3 s
    let (mut lo, mut hi) = (0.5 * boundary, 2.0 * boundary);
    for _ in 0..8 {
        let mid = 0.5 * (lo + hi);
        if max_slip(mid) < 1e-3 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let found = 0.5 * (lo + hi);
    println!("holding boundary by bisection: {found:.4} N vs M g / (2 μ) = {boundary:.4} N ({:+.2}%)", 100.0 * (found / boundary - 1.0));
    assert!((found / boundary - 1.0).abs() < 0.02, "{found} vs {boundary}");
}
