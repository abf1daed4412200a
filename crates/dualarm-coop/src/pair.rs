//! Building a [`CoopModel`] from two URDF chains and a box
//! (docs/spatial-cooperation.md#the-reference-pair), and its start state.
//!
//! The box is held on two opposite faces along its x axis: grasp frame i
//! sits at the centre of its face, `b_1 = (−a/2, 0, 0)`, `b_2 = (a/2, 0, 0)`
//! for a box of size `(a, b, c)`, its z axis the normal into the box and its
//! x axis along the box's −z (so a gripper's fingers open along the box's y).
//!
//! The reference pair is two Franka Pandas facing each other: arm 1 at the
//! world origin, arm 2 at `(d, 0, 0)` turned by π about z, both grasping at
//! `panda_hand_tcp` with the two finger joints locked at the given opening
//! (each finger's mass then joins the hand).

use std::path::Path;

use dualarm::error::{positive, ParamError};
use dualarm_spatial::{Data, Model, Se3, UrdfOptions};
use nalgebra::{Matrix3, Vector3};

use crate::dense::MAX_JOINTS;
use crate::ik;
use crate::inertial::uniform_box;
use crate::model::CoopModel;
use crate::so3;

/// One arm of a pair: its URDF chain and the frame it grasps with.
#[derive(Debug, Clone)]
pub struct ArmSetup<'a> {
    /// The URDF file.
    pub urdf: &'a Path,
    /// The chain to cut, the base placement, the locked joints.
    pub options: UrdfOptions,
    /// The grasp frame: a frame on the chain's last body.
    pub grasp_frame: &'a str,
}

/// The two grasp frames on a box of size `size` (m), in the box's frame (module docs).
pub fn box_grasps(size: [f64; 3]) -> [Se3; 2] {
    // z into the box along +x (grasp 1) or −x (grasp 2), x along the box's −z
    let r1 = Matrix3::from_columns(&[Vector3::new(0.0, 0.0, -1.0), Vector3::new(0.0, 1.0, 0.0), Vector3::new(1.0, 0.0, 0.0)]);
    let r2 = Matrix3::from_columns(&[Vector3::new(0.0, 0.0, -1.0), Vector3::new(0.0, -1.0, 0.0), Vector3::new(-1.0, 0.0, 0.0)]);
    let h = 0.5 * size[0];
    [Se3::new(r1, Vector3::new(-h, 0.0, 0.0)), Se3::new(r2, Vector3::new(h, 0.0, 0.0))]
}

/// Loads both chains and assembles the model holding a uniform box of
/// `mass` (kg) and `size` (m). Errors name the key (`arms.left.*`, `arms.right.*`, `object.*`).
pub fn build(arms: [ArmSetup<'_>; 2], mass: f64, size: [f64; 3], gravity: Vector3<f64>) -> Result<CoopModel, ParamError> {
    positive("object.mass", mass, "kg")?;
    for (k, s) in size.iter().enumerate() {
        positive(&format!("object.size[{k}]"), *s, "m")?;
    }
    let mut models = Vec::with_capacity(2);
    let mut frames = [0; 2];
    for (i, arm) in arms.iter().enumerate() {
        let key = ["arms.left", "arms.right"][i];
        let options = UrdfOptions { gravity, ..arm.options.clone() };
        let m = Model::from_urdf_file(arm.urdf, &options).map_err(|e| ParamError::new(format!("{key}.urdf"), arm.urdf.display(), e.to_string()))?;
        frames[i] = m.frame_id(arm.grasp_frame).ok_or_else(|| ParamError::new(format!("{key}.grasp_frame"), arm.grasp_frame, "a frame of the chain"))?;
        models.push(m);
    }
    let right = models.pop().unwrap_or_else(|| unreachable!());
    let left = models.pop().unwrap_or_else(|| unreachable!());
    CoopModel::new([left, right], frames, uniform_box(mass, size), box_grasps(size), gravity)
}

/// The reference pair (module docs): two Pandas `spacing` m apart, fingers
/// locked at `opening` m each (0 to 0.04), holding a uniform box.
pub fn panda_pair(urdf: &Path, spacing: f64, opening: f64, mass: f64, size: [f64; 3]) -> Result<CoopModel, ParamError> {
    positive("arms.spacing", spacing, "m")?;
    let arm = |base: Se3| UrdfOptions {
        tip: Some("panda_hand".into()),
        base_placement: base,
        ..UrdfOptions::default().lock("panda_finger_joint1", opening).lock("panda_finger_joint2", opening)
    };
    let turned = Se3::new(so3::exp(&Vector3::new(0.0, 0.0, std::f64::consts::PI)), Vector3::new(spacing, 0.0, 0.0));
    build(
        [
            ArmSetup { urdf, options: arm(Se3::identity()), grasp_frame: "panda_hand_tcp" },
            ArmSetup { urdf, options: arm(turned), grasp_frame: "panda_hand_tcp" },
        ],
        mass,
        size,
        Vector3::new(0.0, 0.0, -9.81),
    )
}

/// A Panda posture with the hand level, pointing along the base's +x: the
/// seed of [`start_state`] and the redundant arms' posture.
pub const PANDA_LEVEL_SEED: [f64; 7] = [0.0, -0.3, 0.0, -2.2, 0.0, 1.9, 0.785];

/// The joint angles that hold the object at `pose` (each arm's grasp frame
/// at `pose · B_i`, by [`ik::solve`] from `seeds`), as the state
/// `(q_1, q_2, 0, 0)` at rest. Errors name the arm.
pub fn start_state(model: &CoopModel, pose: &Se3, seeds: [&[f64]; 2]) -> Result<Vec<f64>, ParamError> {
    let mut q = Vec::with_capacity(2 * (model.nv(0) + model.nv(1)));
    for i in 0..2 {
        let key = ["arms.left", "arms.right"][i];
        let arm = &model.arms[i];
        if seeds[i].len() != arm.nv() {
            return Err(ParamError::new(format!("{key}.seed"), format!("{} angles", seeds[i].len()), format!("{} (one per joint)", arm.nv())));
        }
        let target = pose.compose(&model.grasps[i]);
        let mut data = Data::new(arm);
        let qi = ik::solve(arm, &mut data, model.grasp_frames[i], &target, seeds[i])
            .map_err(|e| ParamError::new("trajectory.start", format!("{:?}", pose.translation.as_slice()), format!("a pose arm {} can grasp: {e}", i + 1)))?;
        debug_assert!(qi.len() <= MAX_JOINTS);
        q.extend_from_slice(&qi);
    }
    let n = q.len();
    q.resize(2 * n, 0.0);
    Ok(q)
}
