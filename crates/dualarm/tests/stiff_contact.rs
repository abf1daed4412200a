//! The pad plant's linearised stiff forces (`Plant::stiff_forces`, used by the
//! ROS2 integrator) against finite differences of its own derivative, at
//! states of the pad reference run where the pads stick and where a bristle slides.

use dualarm::experiment::AnyPlant;
use dualarm::plant::stiff::{COORDS, INTERNAL};
use dualarm::plant::{Plant, PlantOutputs};
use dualarm::record::Recorder;
use dualarm::Scenario;
use nalgebra::{DMatrix, Vector6};

/// The pad reference scenario (`squeeze = "auto"`) and its plant state after `t` s.
fn state_at(t: f64) -> (AnyPlant, Vec<f64>) {
    let mut sc = Scenario::default();
    sc.plant.kind = dualarm::scenario::PlantKind::Friction;
    sc.controller.squeeze = dualarm::control::squeeze::Squeeze::Auto;
    sc.sim.dt = Some(1e-4);
    sc.sim.duration = t;
    let mut ex = sc.build().unwrap();
    let mut x = ex.x0.clone();
    dualarm::sim::simulate(&mut ex.system, &mut x, 0.0, ex.dt, ex.steps, &mut Recorder::default()).unwrap();
    let np = ex.system.plant_dim();
    (ex.system.plant.clone(), x[..np].to_vec())
}

fn rate(p: &AnyPlant, x: &[f64]) -> Vec<f64> {
    let kin = dualarm::GraspKinematics::measured(p, 0.0, x).unwrap();
    let mut dx = vec![0.0; x.len()];
    p.derivative(0.0, x, &kin, &Vector6::repeat(1.0), &mut dx, &mut PlantOutputs::default()).unwrap();
    dx
}

/// The analytic J's rows of v̇ and ė over the columns of (p, v, e) against central differences.
/// `tolerance` is relative to max |J|.
fn check(p: &AnyPlant, x: &[f64], tolerance: f64) {
    let f = p.stiff_forces(x).expect("the pad plant has stiff forces");
    let n = 2 * COORDS + INTERNAL;
    let m_inv = f.mass.try_inverse().unwrap();
    let mut jac = DMatrix::<f64>::zeros(n, n);
    jac.view_mut((COORDS, 0), (COORDS, COORDS)).copy_from(&(-m_inv * f.stiffness));
    jac.view_mut((COORDS, COORDS), (COORDS, COORDS)).copy_from(&(-m_inv * f.damping));
    jac.view_mut((COORDS, 2 * COORDS), (COORDS, INTERNAL)).copy_from(&(-m_inv * f.internal_force));
    jac.view_mut((2 * COORDS, 0), (INTERNAL, COORDS)).copy_from(&f.internal_p);
    jac.view_mut((2 * COORDS, COORDS), (INTERNAL, COORDS)).copy_from(&f.internal_v);
    for k in 0..INTERNAL {
        jac[(2 * COORDS + k, 2 * COORDS + k)] = -f.relaxation[k];
    }
    let scale = jac.amax();
    let mut worst: f64 = 0.0;
    for j in 0..n {
        // steps small against the pads' 1e-6 m deflections, so no contact switches
        let h = if j < COORDS {
            1e-10
        } else if j < 2 * COORDS {
            1e-7
        } else {
            1e-11
        };
        let (mut xp, mut xm) = (x.to_vec(), x.to_vec());
        xp[j] += h;
        xm[j] -= h;
        let (fp, fm) = (rate(p, &xp), rate(p, &xm));
        for i in COORDS..n {
            let fd = (fp[i] - fm[i]) / (2.0 * h);
            worst = worst.max((fd - jac[(i, j)]).abs());
        }
    }
    println!("max |J − J_fd| = {worst:.3e} of max |J| = {scale:.3e}");
    assert!(worst < tolerance * scale, "J off by {worst:e} (max |J| = {scale:e})");
}

#[test]
fn linearised_pad_forces_match_finite_differences() {
    // at rest (the preloaded start) J leaves out only gravity's and the
    // preload's geometric terms, ~1e-6 of the pads' stiffness
    let (p, _) = state_at(1e-3);
    let sc = Scenario::default();
    let mut x0 = vec![0.0; p.state_dim()];
    p.initial_state(&nalgebra::Vector3::from(sc.trajectory.start), &mut x0).unwrap();
    check(&p, &x0, 3e-5);
    // moving, it also leaves out the dampers' velocity-dependent geometric
    // terms (c_n ∂δ̇/∂p: 2000 N s/m times rates of order 1), a few 1e-3 of it
    for t in [1e-3, 0.5, 1.0] {
        let (p, x) = state_at(t);
        check(&p, &x, 1e-2);
    }
}
