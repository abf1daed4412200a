//! Locked joints (`UrdfOptions::lock`): the Panda with both finger joints
//! locked equals Pinocchio's `buildReducedModel` (mass matrix, bias forces,
//! the TCP's placement), the fingers' masses joining the hand; a lock that
//! names no joint, a fixed joint or a position outside the limits is refused
//! naming the joint.

mod support;

use std::process::Command;

use dualarm_spatial::{crba, forward_kinematics, frame_placement, nonlinear_effects, Data, Model, UrdfOptions};

const PANDA: &str = "panda_description/urdf/panda.urdf";

fn locked(opening: f64) -> UrdfOptions {
    UrdfOptions { tip: Some("panda_hand".into()), ..UrdfOptions::default() }.lock("panda_finger_joint1", opening).lock("panda_finger_joint2", opening)
}

#[test]
fn the_panda_with_its_fingers_locked_equals_pinocchios_reduced_model() {
    let urdf = support::robot(PANDA);
    let script = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/locked_reference.py");
    let out = Command::new(support::python()).arg(&script).arg(&urdf).arg("0.02").output().unwrap_or_else(|e| panic!("{e}: {}", support::INSTALL));
    assert!(out.status.success(), "{}: {}", script.display(), String::from_utf8_lossy(&out.stderr));
    let reference: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let model = Model::from_urdf_file(&urdf, &locked(0.02)).unwrap();
    let plain = Model::from_urdf_file(&urdf, &UrdfOptions::default()).unwrap();
    assert_eq!(model.nv(), 7);
    assert!((model.total_mass() - plain.total_mass() - 2.0 * 0.015).abs() < 1e-12, "the two 15 g fingers join the hand");
    let tcp = model.frame_id("panda_hand_tcp").unwrap();
    let mut data = Data::new(&model);
    let mut worst = [0.0_f64; 3];
    for s in reference["samples"].as_array().unwrap() {
        let vec = |k: &str| s[k].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect::<Vec<f64>>();
        let (q, v) = (vec("q"), vec("v"));
        let m = crba(&model, &mut data, &q).clone();
        for (i, row) in s["M"].as_array().unwrap().iter().enumerate() {
            for (j, x) in row.as_array().unwrap().iter().enumerate() {
                worst[0] = worst[0].max((m[(i, j)] - x.as_f64().unwrap()).abs());
            }
        }
        let h = nonlinear_effects(&model, &mut data, &q, &v).clone();
        for (i, x) in vec("h").iter().enumerate() {
            worst[1] = worst[1].max((h[i] - x).abs());
        }
        forward_kinematics(&model, &mut data, &q);
        let t = frame_placement(&model, &data, tcp).to_homogeneous();
        for (i, row) in s["tcp"].as_array().unwrap().iter().enumerate() {
            for (j, x) in row.as_array().unwrap().iter().enumerate() {
                worst[2] = worst[2].max((t[(i, j)] - x.as_f64().unwrap()).abs());
            }
        }
    }
    println!("against Pinocchio's reduced model: |ΔM| {:.1e}, |Δ(Cv + g)| {:.1e}, |ΔoMtcp| {:.1e}", worst[0], worst[1], worst[2]);
    assert!(worst[0] < 1e-12 && worst[1] < 1e-11 && worst[2] < 1e-14, "{worst:?}");
}

#[test]
fn a_lock_is_refused_naming_the_joint_when_it_cannot_hold() {
    let urdf = support::robot(PANDA);
    let e = Model::from_urdf_file(&urdf, &UrdfOptions::default().lock("panda_finger_joint9", 0.0)).unwrap_err();
    assert!(e.message.contains("panda_finger_joint9") && e.message.contains("locked"), "{e}");
    let e = Model::from_urdf_file(&urdf, &locked(0.05)).unwrap_err();
    assert!(e.element.contains("panda_finger_joint1") && e.message.contains("0.05") && e.message.contains("limits"), "{e}");
    let e = Model::from_urdf_file(&urdf, &UrdfOptions::default().lock("panda_joint8", 0.0)).unwrap_err();
    assert!(e.element.contains("panda_joint8") && e.message.contains("fixed"), "{e}");
}
