//! Agreement with Pinocchio 4.1 (and MuJoCo 3.17) on real robot descriptions
//! (PyPI example-robot-data 6.0.0): 1000 random (q, v, a, τ) per arm, the
//! values of tests/reference.py. Frame placements and Jacobians to 1e-12
//! (absolute: metres and radians of order 1), the dynamics to 1e-10 relative
//! (‖ours − theirs‖∞ / ‖theirs‖∞). Each test prints its row of the agreement
//! table of docs/spatial.md (`cargo test -p dualarm-spatial --release --test peers -- --nocapture`).

mod support;

use dualarm_spatial::*;
use support::{floats, max_abs, max_rel, Case, CASES};

const SAMPLES: usize = 1000;
const MUJOCO_SAMPLES: usize = 200;

#[derive(Default)]
struct Worst {
    placement: f64,
    jacobian: f64,
    jdot_v: f64,
    rnea: f64,
    crba: f64,
    aba: f64,
    gravity_nle: f64,
    regressor: f64,
    params: f64,
    mujoco_crba: f64,
    mujoco_nle: f64,
}

fn row_major(m: &nalgebra::DMatrix<f64>) -> Vec<f64> {
    let mut out = Vec::with_capacity(m.len());
    for i in 0..m.nrows() {
        for j in 0..m.ncols() {
            out.push(m[(i, j)]);
        }
    }
    out
}

fn compare(case: &Case, seed: u64) {
    let reference = support::reference(case, seed, SAMPLES, MUJOCO_SAMPLES);
    let model = Model::from_urdf_file(support::robot(case.urdf), &UrdfOptions::chain(Some(case.base), Some(case.tip))).unwrap();
    let names: Vec<&str> = model.joints().iter().map(|j| j.name.as_str()).collect();
    let theirs: Vec<&str> = reference["joints"].as_array().unwrap().iter().map(|x| x.as_str().unwrap()).collect();
    assert_eq!(names, theirs, "{}: the chain's joints", case.name);
    let mut data = Data::new(&model);
    let tip = model.frame_id(case.tip).unwrap();
    let mut w = Worst::default();
    for (j, p) in model.joints().iter().zip(reference["params"].as_array().unwrap()) {
        w.params = w.params.max(max_rel(&j.inertia.dynamic_parameters(), &floats(p)));
    }
    let samples = reference["samples"].as_array().unwrap();
    assert_eq!(samples.len(), SAMPLES);
    for s in samples {
        let (q, v, a, tau) = (floats(&s["q"]), floats(&s["v"]), floats(&s["a"]), floats(&s["tau"]));
        forward_kinematics(&model, &mut data, &q);
        update_frame_placements(&model, &mut data);
        let frames = s["frames"].as_object().unwrap();
        assert_eq!(frames.len(), model.frames().len(), "{}: the frames of the sub-chain", case.name);
        for (k, f) in model.frames().iter().enumerate() {
            let h = data.frame_placements[k].to_homogeneous();
            let h: Vec<f64> = (0..16).map(|i| h[(i / 4, i % 4)]).collect();
            let theirs = frames.get(&f.name).unwrap_or_else(|| panic!("{}: Pinocchio has no frame {}", case.name, f.name));
            w.placement = w.placement.max(max_abs(&h, &floats(theirs)));
        }
        for (reference_frame, key) in [(Reference::Local, "j_local"), (Reference::World, "j_world"), (Reference::LocalWorldAligned, "j_lwa")] {
            let j = frame_jacobian(&model, &mut data, &q, tip, reference_frame);
            w.jacobian = w.jacobian.max(max_abs(&row_major(j), &floats(&s[key])));
            let djv = frame_jacobian_time_variation_times_v(&model, &mut data, &q, &v, tip, reference_frame).to_vector();
            let key = key.replace("j_", "djv_");
            w.jdot_v = w.jdot_v.max(max_rel(djv.as_slice(), &floats(&s[key.as_str()])));
        }
        w.rnea = w.rnea.max(max_rel(rnea(&model, &mut data, &q, &v, &a).as_slice(), &floats(&s["rnea"])));
        w.crba = w.crba.max(max_rel(&row_major(crba(&model, &mut data, &q)), &floats(&s["crba"])));
        w.aba = w.aba.max(max_rel(aba(&model, &mut data, &q, &v, &tau).as_slice(), &floats(&s["aba"])));
        w.gravity_nle = w.gravity_nle.max(max_rel(gravity(&model, &mut data, &q).as_slice(), &floats(&s["gravity"])));
        w.gravity_nle = w.gravity_nle.max(max_rel(nonlinear_effects(&model, &mut data, &q, &v).as_slice(), &floats(&s["nle"])));
        w.regressor = w.regressor.max(max_rel(&row_major(joint_torque_regressor(&model, &mut data, &q, &v, &a)), &floats(&s["regressor"])));
    }
    let mj = reference["mujoco"]["samples"].as_array().unwrap();
    for (s, m) in samples.iter().zip(mj) {
        let (q, v) = (floats(&s["q"]), floats(&s["v"]));
        w.mujoco_crba = w.mujoco_crba.max(max_rel(&row_major(crba(&model, &mut data, &q)), &floats(&m["crba"])));
        w.mujoco_nle = w.mujoco_nle.max(max_rel(nonlinear_effects(&model, &mut data, &q, &v).as_slice(), &floats(&m["nle"])));
    }
    println!(
        "| {} ({} joints) | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.1e} |",
        case.name,
        model.nv(),
        w.placement,
        w.jacobian,
        w.jdot_v,
        w.rnea,
        w.crba,
        w.aba,
        w.gravity_nle,
        w.regressor,
        w.params,
        w.mujoco_crba,
        w.mujoco_nle
    );
    let n = case.name;
    assert!(w.placement <= 1e-12, "{n}: frame placements differ from Pinocchio's by {:e}", w.placement);
    assert!(w.jacobian <= 1e-12, "{n}: frame Jacobians differ from Pinocchio's by {:e}", w.jacobian);
    assert!(w.jdot_v <= 1e-10, "{n}: J̇ v differs from Pinocchio's by {:e} relative", w.jdot_v);
    assert!(w.rnea <= 1e-10, "{n}: RNEA differs from Pinocchio's by {:e} relative", w.rnea);
    assert!(w.crba <= 1e-10, "{n}: CRBA differs from Pinocchio's by {:e} relative", w.crba);
    assert!(w.aba <= 1e-10, "{n}: ABA differs from Pinocchio's by {:e} relative", w.aba);
    assert!(w.gravity_nle <= 1e-10, "{n}: gravity or bias forces differ from Pinocchio's by {:e} relative", w.gravity_nle);
    assert!(w.regressor <= 1e-10, "{n}: the regressor differs from Pinocchio's by {:e} relative", w.regressor);
    assert!(w.params <= 1e-12, "{n}: the merged bodies' parameters differ from Pinocchio's by {:e} relative", w.params);
    assert!(w.mujoco_crba <= 1e-10, "{n}: the mass matrix differs from MuJoCo's by {:e} relative", w.mujoco_crba);
    assert!(w.mujoco_nle <= 1e-10, "{n}: the bias forces differ from MuJoCo's by {:e} relative", w.mujoco_nle);
}

#[test]
fn panda_equals_pinocchio_and_mujoco() {
    compare(&CASES[0], 1);
}

#[test]
fn ur5_equals_pinocchio_and_mujoco() {
    compare(&CASES[1], 2);
}

#[test]
fn baxter_right_arm_equals_pinocchio_and_mujoco() {
    compare(&CASES[2], 3);
}

#[test]
fn tiago_dual_left_arm_equals_pinocchio_and_mujoco() {
    compare(&CASES[3], 4);
}
