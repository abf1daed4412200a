//! The dual-arm system as one immutable model: two 3-link arms, the object,
//! the grasp and the elbow branches; and the rigid-grasp kinematics that
//! follow from an object pose (docs/model.md#the-grasp-maps).

use nalgebra::{Matrix3, Vector3};

use crate::arm::{Arm, LinkTrig};
use crate::error::{ArmId, ParamError, PoseError};
use crate::grasp::Grasp;
use crate::linalg::SinCos;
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

/// Two planar 3-link arms holding one object (the reference: docs/model.md#the-reference-scenario).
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
        let grasp = Grasp::new(0.5 * object.width(), offsets, tip_angles);
        Ok(Self { arms, object, grasp, elbows })
    }

    /// The nominal model a controller holds: every mass and inertia, arms and
    /// object, divided by `1 + deviation` (docs/model.md#the-reference-scenario).
    pub fn nominal(&self, deviation: f64) -> Result<Self, ParamError> {
        if !(deviation.is_finite() && deviation > -1.0) {
            return Err(ParamError::new("model.deviation", deviation, "a finite number > -1"));
        }
        let f = 1.0 + deviation;
        Ok(Self { arms: [self.arms[0].scaled_inertial(f)?, self.arms[1].scaled_inertial(f)?], object: self.object.scaled_inertial(f), ..self.clone() })
    }

    /// Joint angles of arm `idx` that put its tip at `tip = (x, y, φ)`, on its
    /// elbow branch ([`DualArm::arm_ik`]).
    pub fn inverse_kinematics(&self, idx: usize, tip: &Vector3<f64>) -> Result<Vector3<f64>, PoseError> {
        Ok(self.arm_ik(idx, tip, SinCos::of(tip.z))?.q())
    }

    /// The inverse kinematics of arm `idx` for its tip at `tip = (x, y, φ)`
    /// whose angle φ has sine and cosine `tip_angle`, on its elbow branch, in
    /// closed form: the wrist `w = p − l_3 u(φ)` is reached by the first two
    /// links (law of cosines), `q_3 = φ − q_1 − q_2`. The link angles'
    /// cosines and sines come without further trigonometric calls: with
    /// `c_2 = cos q_2`, `s_2 = ±√((1 − c_2)(1 + c_2))`, `k = (l_1 + l_2 c_2, l_2 s_2)`
    /// and `q_1 = atan2(w) − atan2(k)`, where `|k|² = |w|²`,
    /// `cos q_1 = (w_x k_x + w_y k_y) / |w|²`, `sin q_1 = (w_y k_x − w_x k_y) / |w|²`;
    /// `φ_2 = q_1 + q_2` by the addition formulas; `φ_3 = φ`. The angles
    /// themselves ([`ArmIk::q`]: four `atan2`/`acos`) only when asked.
    #[inline]
    pub fn arm_ik(&self, idx: usize, tip: &Vector3<f64>, tip_angle: SinCos) -> Result<ArmIk, PoseError> {
        let arm = &self.arms[idx];
        let l = arm.links();
        let (l1, l2, l3) = (l[0].length, l[1].length, l[2].length);
        let (s, c) = (tip_angle.sin, tip_angle.cos);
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
        let sign = self.elbows[idx].sign();
        let sin_q2 = sign * ((1.0 - cos_q2) * (1.0 + cos_q2)).sqrt();
        let (kx, ky) = (l1 + l2 * cos_q2, l2 * sin_q2);
        let (cos_q1, sin_q1) = ((wx * kx + wy * ky) / d2, (wy * kx - wx * ky) / d2);
        let cos = Vector3::new(cos_q1, cos_q1 * cos_q2 - sin_q1 * sin_q2, c);
        let sin = Vector3::new(sin_q1, sin_q1 * cos_q2 + cos_q1 * sin_q2, s);
        Ok(ArmIk { trig: LinkTrig { cos, sin }, wx, wy, kx, ky, cos_q2, sign, tip_angle: tip.z })
    }

    /// Joint angles of both arms for the object pose `z`, rigid grasp.
    pub fn joint_angles(&self, z: &Vector3<f64>) -> Result<[Vector3<f64>; 2], PoseError> {
        let [a, b] = self.grasp_ik(z, SinCos::of(z.z))?;
        Ok([a.q(), b.q()])
    }

    /// Both arms' inverse kinematics ([`DualArm::arm_ik`]) for the object pose
    /// `z` whose θ has sine and cosine `theta` (the tips' `φ_i = θ + α_i` by
    /// [`Grasp::tip_angle`], no further `sin_cos`).
    #[inline]
    pub fn grasp_ik(&self, z: &Vector3<f64>, theta: SinCos) -> Result<[ArmIk; 2], PoseError> {
        let g = &self.grasp;
        Ok([self.arm_ik(0, &g.tip_pose(0, z, theta), g.tip_angle(0, theta))?, self.arm_ik(1, &g.tip_pose(1, z, theta), g.tip_angle(1, theta))?])
    }
}

/// One arm's inverse kinematics at one tip pose ([`DualArm::arm_ik`]): the
/// link angles' cosines and sines, which the dynamics read, and what the joint
/// angles are computed from when asked ([`ArmIk::q`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArmIk {
    /// The link angles' cosines and sines.
    pub trig: LinkTrig<3>,
    wx: f64,
    wy: f64,
    kx: f64,
    ky: f64,
    cos_q2: f64,
    sign: f64,
    tip_angle: f64,
}

impl ArmIk {
    /// The joint angles: `q_1 = atan2(w) − atan2(k)`, `q_2 = ± acos c_2` (the
    /// elbow's sign), `q_3 = φ − q_1 − q_2`, rad.
    #[inline]
    pub fn q(&self) -> Vector3<f64> {
        let q1 = self.wy.atan2(self.wx) - self.ky.atan2(self.kx);
        let q2 = self.sign * self.cos_q2.acos();
        Vector3::new(q1, q2, self.tip_angle - q1 - q2)
    }
}

/// Where a measurement's joint angles come from.
#[derive(Debug, Clone, Copy, PartialEq)]
enum JointAngles {
    /// Read (a state that holds them, or encoders).
    Known([Vector3<f64>; 2]),
    /// The rigid grasp's inverse kinematics, computed when asked.
    Grasp([ArmIk; 2]),
}

/// Everything the rigid grasp fixes at one object state `(z, ż)` (docs/model.md#the-grasp-maps):
/// joint states, tip Jacobians, `A_i = J_i⁻¹ G_i` and
/// `Ȧ_i = J_i⁻¹ (Ġ_i − J̇_i A_i)`, so that `q̇_i = A_i ż` and
/// `q̈_i = A_i z̈ + Ȧ_i ż`. Plain data, computed once per evaluation and shared
/// by plant and controller (their kinematics are the same; only masses differ).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GraspKinematics {
    /// Object pose z = (x, y, θ).
    pub z: Vector3<f64>,
    /// Object velocity ż.
    pub z_dot: Vector3<f64>,
    /// The joint angles ([`GraspKinematics::q`]).
    joint_angles: JointAngles,
    /// Joint rates q̇_i = A_i ż, rad/s.
    pub q_dot: [Vector3<f64>; 2],
    /// Tip Jacobians J_i.
    pub j: [Matrix3<f64>; 2],
    /// Their inverses J_i⁻¹.
    pub j_inv: [Matrix3<f64>; 2],
    /// `A_i = J_i⁻¹ G_i` (the two 3×3 blocks of the paper's A, 6×3).
    pub a: [Matrix3<f64>; 2],
    /// `Ȧ_i`.
    pub a_dot: [Matrix3<f64>; 2],
    /// sin θ and cos θ of the object angle, shared by the grasp maps.
    pub theta_sin_cos: SinCos,
    /// Each arm's link angles' cosines and sines, shared by `H_i`, `C_i`, `G_i`.
    pub link_trig: [LinkTrig<3>; 2],
}

impl Default for GraspKinematics {
    /// Everything zero (the joint angles too).
    fn default() -> Self {
        Self {
            z: Vector3::zeros(),
            z_dot: Vector3::zeros(),
            joint_angles: JointAngles::Known([Vector3::zeros(); 2]),
            q_dot: [Vector3::zeros(); 2],
            j: [Matrix3::zeros(); 2],
            j_inv: [Matrix3::zeros(); 2],
            a: [Matrix3::zeros(); 2],
            a_dot: [Matrix3::zeros(); 2],
            theta_sin_cos: SinCos::default(),
            link_trig: [LinkTrig::default(); 2],
        }
    }
}

impl GraspKinematics {
    /// Computes the grasp kinematics at `(z, ż)` with joint angles `q`
    /// (from [`DualArm::joint_angles`], or measured). Fails when a J_i has
    /// `σ_min < sigma_threshold` (decided by the rigorous lower bound
    /// [`crate::linalg::smallest_singular_value_lower_bound`] where it clears the
    /// threshold, by the exact value elsewhere).
    pub fn new(model: &DualArm, z: &Vector3<f64>, z_dot: &Vector3<f64>, q: [Vector3<f64>; 2], sigma_threshold: f64) -> Result<Self, PoseError> {
        let mut out = Self::default();
        out.set_from_joint_angles(model, z, z_dot, &q, &q.map(|q| LinkTrig::of(&q)), SinCos::of(z.z), sigma_threshold)?;
        Ok(out)
    }

    /// The kinematics at `(z, ż)` with measured joint angles `q` and their link
    /// angles' cosines and sines `trig`, θ's sine and cosine `theta`, written in
    /// place (the hot path: no copy of this ~1 kB record per evaluation). On an
    /// error `self` holds a partial, meaningless state.
    #[inline]
    pub fn set_from_joint_angles(
        &mut self,
        model: &DualArm,
        z: &Vector3<f64>,
        z_dot: &Vector3<f64>,
        q: &[Vector3<f64>; 2],
        trig: &[LinkTrig<3>; 2],
        theta: SinCos,
        sigma_threshold: f64,
    ) -> Result<(), PoseError> {
        self.joint_angles = JointAngles::Known(*q);
        self.set_motion(model, z, z_dot, trig, theta, sigma_threshold)
    }

    /// The kinematics at `(z, ż)` from the rigid grasp's inverse kinematics
    /// `ik` ([`DualArm::grasp_ik`] at `z` with θ's sine and cosine `theta`),
    /// written in place; the joint angles are computed when asked ([`GraspKinematics::q`]).
    #[inline]
    pub fn set_from_grasp_ik(
        &mut self,
        model: &DualArm,
        z: &Vector3<f64>,
        z_dot: &Vector3<f64>,
        ik: &[ArmIk; 2],
        theta: SinCos,
        sigma_threshold: f64,
    ) -> Result<(), PoseError> {
        self.joint_angles = JointAngles::Grasp(*ik);
        self.set_motion(model, z, z_dot, &[ik[0].trig, ik[1].trig], theta, sigma_threshold)
    }

    #[inline]
    fn set_motion(
        &mut self,
        model: &DualArm,
        z: &Vector3<f64>,
        z_dot: &Vector3<f64>,
        trig: &[LinkTrig<3>; 2],
        theta: SinCos,
        sigma_threshold: f64,
    ) -> Result<(), PoseError> {
        let out = self;
        out.z = *z;
        out.z_dot = *z_dot;
        out.theta_sin_cos = theta;
        out.link_trig = *trig;
        for i in 0..2 {
            let arm = &model.arms[i];
            let j = arm.jacobian_at(&trig[i]);
            // the cheap bound decides almost every state; the exact σ_min only near the threshold
            let bound = crate::linalg::smallest_singular_value_lower_bound(&j);
            if bound < sigma_threshold || bound.is_nan() {
                let sigma = crate::linalg::smallest_singular_value(&j);
                if sigma.is_nan() || sigma < sigma_threshold {
                    return Err(PoseError::Singular { arm: ArmId::from_index(i), sigma_min: sigma, threshold: sigma_threshold });
                }
            }
            let singular =
                || PoseError::Singular { arm: ArmId::from_index(i), sigma_min: crate::linalg::smallest_singular_value(&j), threshold: sigma_threshold };
            let j_inv = crate::linalg::inverse3(&j).ok_or_else(singular)?;
            let g = model.grasp.contact_map(i, theta);
            let a = j_inv * g;
            let q_dot = a * z_dot;
            let jd = arm.jacobian_dot_at(&trig[i], &q_dot);
            let gd = model.grasp.contact_map_dot(i, theta, z_dot.z);
            out.j[i] = j;
            out.j_inv[i] = j_inv;
            out.a[i] = a;
            out.q_dot[i] = q_dot;
            out.a_dot[i] = j_inv * (gd - jd * a);
        }
        Ok(())
    }

    /// Joint angles q_i of both arms, rad: as read, or (on the rigid grasp)
    /// from the inverse kinematics the measurement was made with ([`ArmIk::q`],
    /// four `atan2`/`acos` per arm that the dynamics do not need, so computed here).
    #[inline]
    pub fn q(&self) -> [Vector3<f64>; 2] {
        match &self.joint_angles {
            JointAngles::Known(q) => *q,
            JointAngles::Grasp([a, b]) => [a.q(), b.q()],
        }
    }

    /// The smallest singular value σ_min(J_i) of each arm's tip Jacobian,
    /// exact (closed form): computed on demand, for the record, since the
    /// singularity check itself needs only a lower bound.
    pub fn sigma_min(&self) -> [f64; 2] {
        self.j.map(|j| crate::linalg::smallest_singular_value(&j))
    }

    /// Joint angles of both arms as one 6-vector (q1..q6).
    pub fn q6(&self) -> nalgebra::Vector6<f64> {
        let [a, b] = self.q();
        nalgebra::Vector6::new(a.x, a.y, a.z, b.x, b.y, b.z)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn singularity_check_and_recorded_sigma_are_exact() {
        let ex = crate::Scenario::default().build().unwrap();
        let z = Vector3::new(ex.x0[0], ex.x0[1], ex.x0[2]);
        let z_dot = Vector3::new(0.1, -0.05, 0.2);
        let q = ex.model.joint_angles(&z).unwrap();
        let kin = GraspKinematics::new(&ex.model, &z, &z_dot, q, 0.0).unwrap();
        let sigma = kin.sigma_min();
        for i in 0..2 {
            assert_eq!(sigma[i], crate::linalg::smallest_singular_value(&kin.j[i]));
            assert!((sigma[i] - kin.j[i].singular_values().min()).abs() < 1e-9);
        }
        // thresholds just below and just above the exact σ_min of the nearer arm (between bound and σ_min)
        let s = sigma[0].min(sigma[1]);
        assert!(GraspKinematics::new(&ex.model, &z, &z_dot, q, s * (1.0 - 1e-9)).is_ok());
        match GraspKinematics::new(&ex.model, &z, &z_dot, q, s * (1.0 + 1e-9)) {
            Err(PoseError::Singular { sigma_min, .. }) => assert!(sigma.contains(&sigma_min) && sigma_min < s * (1.0 + 1e-9), "{sigma_min} vs {sigma:?}"),
            other => panic!("expected a singular pose, got {other:?}"),
        }
    }
}
