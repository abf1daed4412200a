//! Bad input to the cooperative model is refused before anything is
//! simulated, with an error naming the key, the value and what was expected.

mod support;

use dualarm_coop::pair::{build, panda_pair, start_state, ArmSetup, PANDA_LEVEL_SEED};
use dualarm_spatial::{Se3, UrdfOptions};
use nalgebra::Vector3;

fn pair_with(left: UrdfOptions, grasp_frame: &str) -> String {
    let urdf = support::panda_urdf();
    let right = UrdfOptions { tip: Some("panda_hand".into()), ..UrdfOptions::default() };
    let arms = [ArmSetup { urdf: &urdf, options: left, grasp_frame }, ArmSetup { urdf: &urdf, options: right, grasp_frame: "panda_hand_tcp" }];
    build(arms, 2.0, support::SIZE, Vector3::new(0.0, 0.0, -9.81)).unwrap_err().to_string()
}

#[test]
fn a_chain_too_short_for_a_six_d_grasp_is_refused() {
    let e = pair_with(UrdfOptions::chain(None, Some("panda_link4")), "panda_link4");
    assert!(e.contains("arms.left.urdf") && e.contains("4 joints") && e.contains("6 to 8"), "{e}");
}

#[test]
fn a_grasp_frame_off_the_tip_is_refused() {
    let e = pair_with(UrdfOptions { tip: Some("panda_hand".into()), ..UrdfOptions::default() }, "panda_link5");
    assert!(e.contains("arms.left.grasp_frame") && e.contains("panda_link5") && e.contains("last body"), "{e}");
    let e = pair_with(UrdfOptions { tip: Some("panda_hand".into()), ..UrdfOptions::default() }, "no_such_frame");
    assert!(e.contains("arms.left.grasp_frame") && e.contains("no_such_frame"), "{e}");
}

#[test]
fn a_box_the_arms_cannot_reach_is_refused_naming_the_arm() {
    let model = support::model();
    let far = Se3::from_translation(Vector3::new(0.5, 0.0, 2.5));
    let e = start_state(&model, &far, [&PANDA_LEVEL_SEED, &PANDA_LEVEL_SEED]).unwrap_err().to_string();
    assert!(e.contains("trajectory.start") && e.contains("arm 1") && e.contains("out of reach"), "{e}");
}

#[test]
fn a_finger_opening_outside_its_limits_and_a_massless_box_are_refused() {
    let e = panda_pair(&support::panda_urdf(), 1.0, 0.06, 2.0, support::SIZE).unwrap_err().to_string();
    assert!(e.contains("arms.left.urdf") && e.contains("panda_finger_joint1") && e.contains("limits"), "{e}");
    let e = panda_pair(&support::panda_urdf(), 1.0, 0.02, 0.0, support::SIZE).unwrap_err().to_string();
    assert!(e.contains("object.mass"), "{e}");
}

#[test]
fn a_state_without_the_adapted_parameters_is_refused() {
    use dualarm_coop::closed_loop::CoopLoop;
    use dualarm_coop::control::{CoopController, Gains};
    let (model, chain, mut x) = support::chain();
    let posture = support::posture(&x);
    let controller = CoopController::new(model, Gains { object_rate: 100.0, ..Gains::default() }, [&posture[0], &posture[1]]);
    let mut run = CoopLoop::new(chain, Some((controller, support::path(2.0))));
    let e = run.step(0.0, &mut x, 1e-3).unwrap_err().to_string();
    assert!(e.contains("28 entries, the system 38"), "{e}");
}
