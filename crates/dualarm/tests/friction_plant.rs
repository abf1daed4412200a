//! The finger-pad plant on its own: the preloaded start is a static
//! equilibrium under the torques that balance it, energy is conserved without
//! damping, the contact forces are equal and opposite, and a too-large step is
//! refused by `build()`.

use dualarm::closed_loop::ClosedLoop;
use dualarm::control::{ControlOutputs, Controller};
use dualarm::model::GraspKinematics;
use dualarm::plant::pad_law::PadLaw;
use dualarm::plant::pad_plant::PadPlant;
use dualarm::plant::{Plant, PlantOutputs};
use dualarm::scenario::PlantKind;
use dualarm::sim::simulate;
use dualarm::trajectory::Reference;
use dualarm::Scenario;
use nalgebra::{Vector3, Vector6};

/// Constant joint torques.
#[derive(Debug, Clone)]
struct Constant(Vector6<f64>);

impl Controller for Constant {
    fn state_dim(&self) -> usize {
        0
    }
    fn initial_state(&self, _x: &mut [f64]) {}
    fn control(&mut self, _t: f64, _kin: &GraspKinematics, _r: &Reference, _s: &[f64], _d: &mut [f64]) -> ControlOutputs {
        ControlOutputs { tau: self.0, ..Default::default() }
    }
    fn project_state(&self, _state: &mut [f64]) {}
}

fn plant(pad: PadLaw) -> (PadPlant, Vec<f64>) {
    let sc = Scenario::default();
    let p = PadPlant::new(sc.dual_arm().unwrap(), pad, 1e-3);
    let mut x = vec![0.0; p.state_dim()];
    p.initial_state(&Vector3::from(sc.trajectory.start), &mut x).unwrap();
    (p, x)
}

/// The torques that hold the arms still against gravity and the pads' forces at `x`:
/// `τ_i = G_i + Σ_j J_cijᵀ F_ij`.
fn balancing_torques(p: &PadPlant, x: &[f64]) -> Vector6<f64> {
    let contacts = p.contacts(x);
    let mut tau = Vector6::zeros();
    for i in 0..2 {
        let q = Vector3::new(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
        let mut t = p.model().arms[i].gravity_torque(&q);
        for c in &contacts[i] {
            t += c.jacobian.transpose() * c.force;
        }
        tau.fixed_rows_mut::<3>(3 * i).copy_from(&t);
    }
    tau
}

#[test]
fn preloaded_start_is_a_static_equilibrium() {
    let pad = PadLaw::default();
    let (p, x) = plant(pad);
    let tau = balancing_torques(&p, &x);
    let kin = dualarm::GraspKinematics::measured(&p, 0.0, &x).unwrap();
    let mut dx = vec![0.0; x.len()];
    let mut out = PlantOutputs::default();
    p.derivative(0.0, &x, &kin, &tau, &mut dx, &mut out).unwrap();
    let worst = dx.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    println!(
        "preloaded start: pad forces f = ({:.3}, {:.3}) N, λ = ({:.3}, {:.3}) N; max |dx/dt| = {worst:.3e}",
        out.wrench[0].f, out.wrench[1].f, out.wrench[0].lambda, out.wrench[1].lambda
    );
    // forces of ~10 N from a 1e7 N/m spring: rounding leaves ~1e-9 m/s²
    assert!(worst < 1e-8, "{dx:?}");
    for i in 0..2 {
        assert!((out.wrench[i].f - pad.preload).abs() < 1e-6);
        assert!((out.wrench[i].lambda + 0.5 * 9.8).abs() < 1e-6, "each pad carries half the weight");
        assert!(out.slip[i].abs() < 1e-12 && out.gap[i] == 0.0);
    }
    assert!(out.held);
    assert!((out.resultant - Vector3::new(0.0, 9.8, 0.0)).norm() < 1e-6);
}

#[test]
fn energy_is_conserved_without_damping() {
    // no damping, friction high enough that nothing slides; constant torques are conservative
    // (potential −τ·q), so E = T + V_gravity + V_pads − τ·q is a constant of the motion
    let pad = PadLaw { damping: 0.0, tangential_damping: 0.0, friction: 100.0, ..PadLaw::default() };
    let (p, x0) = plant(pad);
    // the balancing torques with twice the squeeze: the arms and object start off equilibrium and oscillate
    let mut tau = balancing_torques(&p, &x0);
    let kin = dualarm::GraspKinematics::measured(&p, 0.0, &x0).unwrap();
    let jbt = p.model().grasp.force_jacobian_t(dualarm::linalg::SinCos::of(x0[8]), &kin.j);
    tau += jbt * (p.model().grasp.internal_force() * pad.preload * 2f64.sqrt());
    let elastic = |p: &PadPlant, x: &[f64]| {
        let c = p.contacts(x);
        (0..4).map(|k| p.pad().energy(c[k / 2][k % 2].penetration, x[18 + k])).sum::<f64>()
    };
    let work = |x: &[f64]| (0..6).map(|k| tau[k] * x[k]).sum::<f64>();
    let total = |p: &PadPlant, x: &[f64]| p.energy(x).unwrap() - work(x);
    let e0 = total(&p, &x0);
    let sc = Scenario::default();
    let sys = ClosedLoop::new(p, Constant(tau), sc.quintic().unwrap());
    let duration = 0.5;
    let run = |dt: f64| {
        let mut sys = sys.clone();
        let mut x = x0.clone();
        let (mut drift, mut swing, mut scale): (f64, f64, f64) = (0.0, 0.0, 0.0);
        let mut obs = |_t: f64, x: &[f64], s: &ClosedLoop<PadPlant, Constant>| {
            drift = drift.max((total(&s.plant, x) - e0).abs());
            swing = swing.max((x[0] - x0[0]).abs());
            scale = scale.max(elastic(&s.plant, x));
        };
        simulate(&mut sys, &mut x, 0.0, dt, (duration / dt).round() as usize, &mut obs).unwrap();
        // relative to the scale of the oscillation's energy: the most the pads store
        println!("undamped pads, {duration} s at dt = {dt:e}: max |ΔE| = {drift:.3e} J = {:.2e} of the pads' largest elastic energy {scale:.3e} J; q_11 swung {swing:.3e} rad", drift / scale);
        assert!(swing > 1e-7, "the test must move");
        drift / scale
    };
    let (coarse, fine) = (run(1e-4), run(5e-5));
    println!("ratio {:.1}", coarse / fine);
    assert!(coarse < 2e-2 && fine < 2e-3, "energy drift {coarse:e}, {fine:e}");
    assert!(coarse / fine > 8.0, "RK4's energy error should fall ~16x when the step halves: {}", coarse / fine);
}

#[test]
fn too_large_a_step_is_refused_with_the_bound() {
    let mut sc = Scenario::default();
    sc.plant.kind = PlantKind::Friction;
    sc.plant.friction.stiffness = 1e7;
    sc.sim.dt = Some(1e-3);
    let err = sc.build().unwrap_err().to_string();
    println!("{err}");
    assert!(err.starts_with("sim.dt = 0.001") && err.contains("stability bound"), "{err}");
    sc.sim.dt = Some(1e-5);
    sc.build().unwrap();
}
