//! The dual-arm system as one immutable model: two 3-link arms, the object,
//! the grasp and the elbow branches; and the rigid-grasp kinematics that
//! follow from an object pose (MODEL.md section 3).

use nalgebra::{Matrix3, Vector3};

use crate::arm::Arm;
use crate::error::{ArmId, ParamError, PoseError};
use crate::grasp::Grasp;
use crate::object::Object;

/// Which of the two inverse-kinematics solutions an arm takes: the sign of its
/// second (elbow) joint angle `q_2`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Elbow {
    /// `q_2 > 0`.
    Positive,
    /// `q_2 < 0`.
    Negative,
}

impl Elbow {
    fn sign(self) -> f64 {
        match self {
            Elbow::Positive => 1.0,
            Elbow::Negative => -1.0,
        }
    }
}

/// Two planar 3-link arms holding one object (the reference: MODEL.md section 5).
#[derive(Debug, Clone, PartialEq)]
pub struct DualArm {
    /// Arm 1 (left) and arm 2 (right).
    pub arms: [Arm<3>; 2],
    /// The held object.
    pub object: Object,
    /// Contact geometry.
    pub grasp: Grasp,
    /// Elbow branch of each arm.
    pub elbows: [Elbow; 2],
}

impl DualArm {
    /// Assembles the model. The grasp's half-width must be the object's L/2.
    pub fn new(arms: [Arm<3>; 2], object: Object, offsets: [f64; 2], tip_angles: [f64; 2], elbows: [Elbow; 2]) -> Result<Self, ParamError> {
        for (i, y) in offsets.iter().enumerate() {
            crate::error::finite(&format!("grasp.offsets[{i}]"), *y, "m")?;
            if y.abs() > 0.5 * object.height() {
                return Err(ParamError::new(format!("grasp.offsets[{i}]"), y, format!("a contact on the face, |Y| <= height/2 = {}", 0.5 * object.height())));
            }
        }
        for (i, a) in tip_angles.iter().enumerate() {
            crate::error::finite(&format!("grasp.tip_angles[{i}]"), *a, "rad")?;
        }
        let grasp = Grasp { half_width: 0.5 * object.width(), offsets, tip_angles };
        Ok(Self { arms, object, grasp, elbows })
    }

    /// The nominal model a controller holds: every mass and inertia, arms and
    /// object, divided by `1 + deviation` (MODEL.md section 5).
    pub fn nominal(&self, deviation: f64) -> Result<Self, ParamError> {
        if !(deviation.is_finite() && deviation > -1.0) {
            return Err(ParamError::new("model.deviation", deviation, "a finite number > -1"));
        }
        let f = 1.0 + deviation;
        Ok(Self { arms: [self.arms[0].scaled_inertial(f)?, self.arms[1].scaled_inertial(f)?], object: self.object.scaled_inertial(f), ..self.clone() })
    }

    /// Joint angles of arm `idx` that put its tip at `tip = (x, y, φ)`, on its
    /// elbow branch. Closed form: the wrist `w = p − l_3 u(φ)` is reached by
    /// the first two links (law of cosines), then `q_3 = φ − q_1 − q_2`.
    pub fn inverse_kinematics(&self, idx: usize, tip: &Vector3<f64>) -> Result<Vector3<f64>, PoseError> {
        let arm = &self.arms[idx];
        let l = arm.links();
        let (l1, l2, l3) = (l[0].length, l[1].length, l[2].length);
        let (s, c) = tip.z.sin_cos();
        let wx = tip.x - l3 * c - arm.base().x;
        let wy = tip.y - l3 * s - arm.base().y;
        let d2 = wx * wx + wy * wy;
        let cos_q2 = (d2 - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
        if !cos_q2.is_finite() {
            return Err(PoseError::NonFinite { what: "object pose" });
        }
        if cos_q2.abs() > 1.0 {
            return Err(PoseError::OutOfReach { arm: ArmId::from_index(idx), distance: d2.sqrt(), min: (l1 - l2).abs(), max: l1 + l2 });
        }
        let q2 = self.elbows[idx].sign() * cos_q2.acos();
        let q1 = wy.atan2(wx) - (l2 * q2.sin()).atan2(l1 + l2 * cos_q2);
        Ok(Vector3::new(q1, q2, tip.z - q1 - q2))
    }

    /// Joint angles of both arms for the object pose `z`, rigid grasp.
    pub fn joint_angles(&self, z: &Vector3<f64>) -> Result<[Vector3<f64>; 2], PoseError> {
        Ok([self.inverse_kinematics(0, &self.grasp.tip_pose(0, z))?, self.inverse_kinematics(1, &self.grasp.tip_pose(1, z))?])
    }
}

/// Everything the rigid grasp fixes at one object state `(z, ż)` (MODEL.md
/// section 3): joint states, tip Jacobians, `A_i = J_i⁻¹ G_i` and
/// `Ȧ_i = J_i⁻¹ (Ġ_i − J̇_i A_i)`, so that `q̇_i = A_i ż` and
/// `q̈_i = A_i z̈ + Ȧ_i ż`. Plain data, computed once per evaluation and shared
/// by plant and controller (their kinematics are the same; only masses differ).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GraspKinematics {
    /// Object pose z = (x, y, θ).
    pub z: Vector3<f64>,
    /// Object velocity ż.
    pub zd: Vector3<f64>,
    /// Joint angles q_i, rad.
    pub q: [Vector3<f64>; 2],
    /// Joint rates q̇_i = A_i ż, rad/s.
    pub qd: [Vector3<f64>; 2],
    /// Tip Jacobians J_i.
    pub j: [Matrix3<f64>; 2],
    /// Their inverses J_i⁻¹.
    pub j_inv: [Matrix3<f64>; 2],
    /// `A_i = J_i⁻¹ G_i` (the two 3×3 blocks of the paper's A, 6×3).
    pub a: [Matrix3<f64>; 2],
    /// `Ȧ_i`.
    pub a_dot: [Matrix3<f64>; 2],
    /// Smallest singular value of each J_i.
    pub sigma_min: [f64; 2],
}

impl GraspKinematics {
    /// Computes the grasp kinematics at `(z, ż)` with joint angles `q`
    /// (from [`DualArm::joint_angles`], or measured). Fails when a J_i has
    /// `σ_min < sigma_threshold`.
    pub fn new(model: &DualArm, z: &Vector3<f64>, zd: &Vector3<f64>, q: [Vector3<f64>; 2], sigma_threshold: f64) -> Result<Self, PoseError> {
        let mut out = GraspKinematics {
            z: *z,
            zd: *zd,
            q,
            qd: [Vector3::zeros(); 2],
            j: [Matrix3::zeros(); 2],
            j_inv: [Matrix3::zeros(); 2],
            a: [Matrix3::zeros(); 2],
            a_dot: [Matrix3::zeros(); 2],
            sigma_min: [0.0; 2],
        };
        for i in 0..2 {
            let arm = &model.arms[i];
            let j = arm.jacobian(&q[i]);
            let sigma = crate::linalg::smallest_singular_value(&j);
            if sigma.is_nan() || sigma < sigma_threshold {
                return Err(PoseError::Singular { arm: ArmId::from_index(i), sigma_min: sigma, threshold: sigma_threshold });
            }
            let j_inv = j.try_inverse().ok_or(PoseError::Singular { arm: ArmId::from_index(i), sigma_min: sigma, threshold: sigma_threshold })?;
            let g = model.grasp.contact_map(i, z.z);
            let a = j_inv * g;
            let qd = a * zd;
            let jd = arm.jacobian_dot(&q[i], &qd);
            let gd = model.grasp.contact_map_dot(i, z.z, zd.z);
            out.j[i] = j;
            out.j_inv[i] = j_inv;
            out.a[i] = a;
            out.qd[i] = qd;
            out.a_dot[i] = j_inv * (gd - jd * a);
            out.sigma_min[i] = sigma;
        }
        Ok(out)
    }

    /// Joint angles of both arms as one 6-vector (q1..q6).
    pub fn q6(&self) -> nalgebra::Vector6<f64> {
        let [a, b] = self.q;
        nalgebra::Vector6::new(a.x, a.y, a.z, b.x, b.y, b.z)
    }
}
