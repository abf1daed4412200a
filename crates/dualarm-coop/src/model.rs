//! The cooperative model (docs/spatial-cooperation.md#the-model): two arms,
//! each a `dualarm-spatial` model placed in the world with a grasp frame on
//! its last body, and the object with its ten inertial parameters and the
//! two grasp frames on it. The plant's model and the controller's nominal
//! one are both a [`CoopModel`]; [`CoopModel::scaled`] makes the nominal one
//! of a model deviation.

use dualarm::error::ParamError;
use dualarm_spatial::{Frame, JointSpec, Model, Se3};
use nalgebra::Vector3;

use crate::dense::MAX_JOINTS;
use crate::inertial::{consistency_margin, Params};

/// Two arms holding one object, immutable once built.
#[derive(Debug, Clone, PartialEq)]
pub struct CoopModel {
    /// Arm 1 (index 0) and arm 2, each with its base placement and gravity.
    pub arms: [Model; 2],
    /// The index of each arm's grasp frame (on its last body).
    pub grasp_frames: [usize; 2],
    /// The object's ten parameters about its frame (its centre), body axes.
    pub object: Params,
    /// `B_i`: grasp frame i in the object's frame (its z axis the normal into the object).
    pub grasps: [Se3; 2],
    /// Gravity in the world frame, m/s².
    pub gravity: Vector3<f64>,
}

/// The joint specifications of a model (to rebuild it changed).
pub fn joint_specs(model: &Model) -> Vec<JointSpec> {
    model
        .joints()
        .iter()
        .map(|j| JointSpec {
            name: j.name.clone(),
            kind: j.kind,
            placement: j.placement,
            axis: j.axis,
            limits: j.limits,
            body_name: j.body_name.clone(),
            inertia: j.inertia,
        })
        .collect()
}

/// The frames a model has beyond its base and bodies (the ones `Model::new` takes).
pub fn extra_frames(model: &Model) -> Vec<Frame> {
    model.frames()[1 + model.nv()..].to_vec()
}

fn as_param(field: &str) -> impl Fn(dualarm_spatial::ModelError) -> ParamError + '_ {
    move |e| ParamError::new(format!("{field}.{}", e.field), e.value, e.expected)
}

/// `model` with frame `name` added at `placement` on its last body; the index of the new frame.
pub fn with_tip_frame(model: &Model, name: &str, placement: Se3, field: &str) -> Result<(Model, usize), ParamError> {
    let mut frames = extra_frames(model);
    frames.push(Frame { name: name.to_string(), parent: Some(model.nv() - 1), placement });
    let m = Model::new(model.name(), model.base_name(), *model.base_placement(), *model.gravity(), joint_specs(model), frames).map_err(as_param(field))?;
    let tip = m.frame_id(model.frames()[model.tip_frame()].name.as_str()).unwrap_or(m.tip_frame());
    let id = m.frame_id(name).unwrap_or(0);
    Ok((m.with_tip_frame(tip).map_err(as_param(field))?, id))
}

impl CoopModel {
    /// Validates and assembles the model. Each grasp frame must sit on its
    /// arm's last body (a grasp frame on an earlier body would leave the
    /// joints after it free); 6 to [`MAX_JOINTS`] joints per arm; the
    /// object's parameters physically consistent.
    pub fn new(arms: [Model; 2], grasp_frames: [usize; 2], object: Params, grasps: [Se3; 2], gravity: Vector3<f64>) -> Result<Self, ParamError> {
        for (i, arm) in arms.iter().enumerate() {
            let key = ["arms.left", "arms.right"][i];
            if arm.nv() < 6 || arm.nv() > MAX_JOINTS {
                return Err(ParamError::new(
                    format!("{key}.urdf"),
                    format!("a chain of {} joints", arm.nv()),
                    format!("6 to {MAX_JOINTS} joints (a rigid grasp constrains all 6 directions)"),
                ));
            }
            let frame =
                arm.frames().get(grasp_frames[i]).ok_or_else(|| ParamError::new(format!("{key}.grasp_frame"), grasp_frames[i], "a frame of the arm"))?;
            if frame.parent != Some(arm.nv() - 1) {
                let on = match frame.parent {
                    Some(j) => format!("on the body of joint {} ({})", arm.joints()[j].name, arm.joints()[j].body_name),
                    None => "on the base".to_string(),
                };
                return Err(ParamError::new(
                    format!("{key}.grasp_frame"),
                    format!("\"{}\" ({on})", frame.name),
                    format!("a frame on the chain's last body ({}): a grasp off the tip leaves the joints after it free", arm.joints()[arm.nv() - 1].body_name),
                ));
            }
            if (arm.gravity() - gravity).norm() > 0.0 {
                return Err(ParamError::new(format!("{key}.urdf"), "a model with other gravity", "the scenario's gravity"));
            }
        }
        if !object.iter().all(|x| x.is_finite()) || object[0] <= 0.0 || consistency_margin(&object) < 0.0 {
            return Err(ParamError::new(
                "object",
                format!("{object:?}"),
                "a positive mass and a physically consistent inertia (positive semidefinite pseudo-inertia)",
            ));
        }
        Ok(Self { arms, grasp_frames, object, grasps, gravity })
    }

    /// Joints of arm `i`.
    pub fn nv(&self, i: usize) -> usize {
        self.arms[i].nv()
    }

    /// The same model with every mass and inertia (each body's ten
    /// parameters, the object's too) multiplied by `factor` (> 0): the
    /// controller's nominal model under `model.deviation = d` is `scaled(1/(1 + d))`.
    pub fn scaled(&self, factor: f64) -> Result<Self, ParamError> {
        let mut arms = self.arms.clone();
        for (i, arm) in arms.iter_mut().enumerate() {
            let mut joints = joint_specs(arm);
            for j in &mut joints {
                j.inertia.mass *= factor;
                j.inertia.first_moment *= factor;
                j.inertia.rotational *= factor;
            }
            let tip = arm.tip_frame();
            let rebuilt = Model::new(arm.name(), arm.base_name(), *arm.base_placement(), *arm.gravity(), joints, extra_frames(arm))
                .map_err(as_param(["arms.left", "arms.right"][i]))?;
            *arm = rebuilt.with_tip_frame(tip).map_err(as_param("model"))?;
        }
        Self::new(arms, self.grasp_frames, self.object.map(|p| p * factor), self.grasps, self.gravity)
    }

    /// The same model holding another object (parameters about its centre).
    pub fn with_object(&self, object: Params) -> Result<Self, ParamError> {
        Self::new(self.arms.clone(), self.grasp_frames, object, self.grasps, self.gravity)
    }

    /// Grasp frame i's placement on its arm's last body (in that body's joint frame).
    pub fn grasp_on_body(&self, i: usize) -> Se3 {
        self.arms[i].frames()[self.grasp_frames[i]].placement
    }
}
