//! The finger-pad plant (docs/model.md#the-finger-pad-plant): the two arms and the
//! object are separate bodies, held together only by the contact forces of two
//! flat pads, so the grasp can slip, open or drop the object.
//!
//! Each tip carries a flat pad of half-width w, perpendicular to the last
//! link, with a contact point at each end: `c_ij = p_i + σ_j w t_i`, σ_j = ∓1,
//! `t_i = (−sin φ_i, cos φ_i)` (φ_i the tip angle). Each point obeys the law of
//! [`super::pad_law`] against the object's face i (at `s_i L/2` along u, `s_i` =
//! [`side_sign`]): penetration `δ = L/2 − s_i (c − o)·u`, tangential
//! coordinate `η = (c − o)·n`, a contact only while `0 < δ < L/2` and
//! `|η| ≤ h/2` (the point is on the face). The force on the object,
//! `F = −s_i f_n u + f_t n`, acts at c; the pad gets −F through the point
//! Jacobian `J_c = J_0i − σ_j w d_i 1ᵀ` (`d_i` the pad's normal, along the last link).
//!
//! Dynamics (docs/model.md#the-finger-pad-plant): `H_i q̈_i + C_i q̇_i + G_i = τ_i − Σ_j J_cijᵀ F_ij`,
//! `H_z z̈ + g_z = Σ_ij (F_ij, (c_ij − o) × F_ij)`.
//!
//! State (23): `q_1, q_2, z` (9), their rates (9), the bristle deflections
//! `e` of the four points (pad 1's ends −w, +w, then pad 2's), m, and the time
//! since the object was released, s (0 while it is held; its rate is 1 from
//! the instant no pad touches it or a pad has slid off its face). Once released
//! the pads no longer act on the object: this contact law describes a pad on
//! its own face, not a falling object striking the arms anywhere, so a drop is
//! final. Being part of the state, the release keeps the plant a plain ODE.
//!
//! What a controller measures ([`Plant::measure`]): the joint encoders q_i and
//! the object's pose and velocity (z, ż), turned into the rigid-grasp
//! kinematics the controller was designed for (its q̇_i = A_i ż is then what the
//! rigid grasp implies, not the arms' own rates).

use nalgebra::{Complex, DMatrix, Matrix2x3, SMatrix, SVector, Vector2, Vector3, Vector6};

use super::pad_law::PadLaw;
use super::rigid::paper_wrench;
use super::stiff::StiffForces;
use super::{Plant, PlantOutputs};
use crate::arm::LinkTrig;
use crate::error::{PoseError, SimError};
use crate::grasp::side_sign;
use crate::linalg::SinCos;
use crate::model::{DualArm, GraspKinematics};

/// Length of the plant's state.
pub const STATE_DIM: usize = 23;
/// Offset of the rates in the state.
const RATES: usize = 9;
/// Offset of the bristle deflections in the state.
const BRISTLES: usize = 18;
/// Offset of the time since the release.
const RELEASED: usize = 22;
/// σ_j of the two ends of a pad.
const ENDS: [f64; 2] = [-1.0, 1.0];

/// The finger-pad plant.
#[derive(Debug, Clone)]
pub struct PadPlant {
    model: DualArm,
    pad: PadLaw,
    sigma_threshold: f64,
}

/// Everything about one contact point at one state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactPoint {
    /// Position c, m.
    pub position: Vector2<f64>,
    /// Penetration δ, m (> 0: inside the face).
    pub penetration: f64,
    /// Whether the point is on the face (|η| ≤ h/2).
    pub on_face: bool,
    /// Force on the object F, N (zero when not in contact).
    pub force: Vector2<f64>,
    /// Normal force f_n, N.
    pub normal: f64,
    /// Bristle rate ė, m/s.
    pub bristle_rate: f64,
    /// Point Jacobian J_c (2×3) of the pad point on its arm.
    pub jacobian: Matrix2x3<f64>,
    /// Whether the contact law acts: held, on the face and pressed in (0 < δ < L/2).
    pub in_contact: bool,
    /// Whether the friction force is inside the cone (the bristle sticks).
    pub sticking: bool,
}

#[inline]
fn cross(a: &Vector2<f64>, b: &Vector2<f64>) -> f64 {
    a.x * b.y - a.y * b.x
}

/// The state's parts: joint angles, object pose, their rates, bristles.
struct View<'a>(&'a [f64]);

impl View<'_> {
    fn q(&self, i: usize) -> Vector3<f64> {
        Vector3::new(self.0[3 * i], self.0[3 * i + 1], self.0[3 * i + 2])
    }
    fn q_dot(&self, i: usize) -> Vector3<f64> {
        let o = RATES + 3 * i;
        Vector3::new(self.0[o], self.0[o + 1], self.0[o + 2])
    }
    fn z(&self) -> Vector3<f64> {
        Vector3::new(self.0[6], self.0[7], self.0[8])
    }
    fn z_dot(&self) -> Vector3<f64> {
        Vector3::new(self.0[15], self.0[16], self.0[17])
    }
    fn bristle(&self, i: usize, j: usize) -> f64 {
        self.0[BRISTLES + 2 * i + j]
    }
}

/// What the contact law and the arms' dynamics take from the joint angles and
/// θ, computed once per state: each arm's link angles with their sines and
/// cosines, its tip pose, and θ's sine and cosine (the same values the
/// per-call `sin_cos` of the arm's functions would give).
struct Bodies {
    angles: [LinkTrig<3>; 2],
    tips: [Vector3<f64>; 2],
    theta: SinCos,
}

/// Tip pose `(x, y, φ)` of arm `idx` at state `x` from its link angles' cosines and sines.
fn tip_pose(model: &DualArm, x: &[f64], idx: usize, trig: &LinkTrig<3>) -> Vector3<f64> {
    let arm = &model.arms[idx];
    let p = arm.tip_position_at(trig);
    Vector3::new(p.x, p.y, arm.absolute_angles(&View(x).q(idx))[2])
}

impl Bodies {
    fn new(model: &DualArm, x: &[f64]) -> Self {
        let v = View(x);
        let angles = [LinkTrig::of(&v.q(0)), LinkTrig::of(&v.q(1))];
        let tips = [tip_pose(model, x, 0, &angles[0]), tip_pose(model, x, 1, &angles[1])];
        Self { angles, tips, theta: SinCos::of(x[8]) }
    }

    /// The same values from `kin`, this state's measurement (which holds the
    /// link angles' sines and cosines, and θ's): no `sin_cos` again.
    fn of_measurement(model: &DualArm, x: &[f64], kin: &GraspKinematics) -> Self {
        debug_assert!((0..2).all(|i| kin.q()[i] == View(x).q(i)) && kin.theta_sin_cos.sin == x[8].sin(), "kin is the measurement of x");
        let angles = kin.link_trig;
        let tips = [tip_pose(model, x, 0, &angles[0]), tip_pose(model, x, 1, &angles[1])];
        Self { angles, tips, theta: kin.theta_sin_cos }
    }
}

impl PadPlant {
    /// A pad plant of `model` with the contact law `pad` (validated by the caller,
    /// [`PadLaw::validate`]); a pose with σ_min(J_i) < `sigma_threshold` ends the run.
    pub fn new(model: DualArm, pad: PadLaw, sigma_threshold: f64) -> Self {
        Self { model, pad, sigma_threshold }
    }

    /// The physical model.
    pub fn model(&self) -> &DualArm {
        &self.model
    }

    /// The contact law.
    pub fn pad(&self) -> &PadLaw {
        &self.pad
    }

    /// The four contact points (pad i, end j) at state `x`.
    pub fn contacts(&self, x: &[f64]) -> [[ContactPoint; 2]; 2] {
        self.contacts_at(x, &Bodies::new(&self.model, x))
    }

    /// [`PadPlant::contacts`] from the state's link angles and tips, computed once.
    fn contacts_at(&self, x: &[f64], bodies: &Bodies) -> [[ContactPoint; 2]; 2] {
        let v = View(x);
        let z = v.z();
        let z_dot = v.z_dot();
        let (s, c) = (bodies.theta.sin, bodies.theta.cos);
        let u = Vector2::new(c, s);
        let n = Vector2::new(-s, c);
        let o = Vector2::new(z.x, z.y);
        let half_l = self.model.grasp.half_width;
        let half_h = 0.5 * self.model.object.height();
        let w = self.pad.half_width;
        let released = x[RELEASED] > 0.0;
        let mut out = [[ContactPoint {
            position: Vector2::zeros(),
            penetration: 0.0,
            on_face: false,
            force: Vector2::zeros(),
            normal: 0.0,
            bristle_rate: 0.0,
            jacobian: Matrix2x3::zeros(),
            in_contact: false,
            sticking: false,
        }; 2]; 2];
        for i in 0..2 {
            let arm = &self.model.arms[i];
            let ang = &bodies.angles[i];
            let q_dot = v.q_dot(i);
            let tip = bodies.tips[i];
            let j = arm.jacobian_at(ang);
            // the tip angle is φ_3, whose sine and cosine the link angles hold
            let (sp, cp) = (ang.sin[2], ang.cos[2]);
            let d = Vector2::new(cp, sp);
            let t = Vector2::new(-sp, cp);
            let p = Vector2::new(tip.x, tip.y);
            let side = side_sign(i);
            for (k, sigma) in ENDS.iter().enumerate() {
                let pos = p + sigma * w * t;
                let mut jc = j.fixed_rows::<2>(0).into_owned();
                for m in 0..3 {
                    jc[(0, m)] -= sigma * w * d.x;
                    jc[(1, m)] -= sigma * w * d.y;
                }
                let r = pos - o;
                let penetration = half_l - side * r.dot(&u);
                let on_face = r.dot(&n).abs() <= half_h;
                let v_pad = jc * q_dot;
                let v_obj = Vector2::new(z_dot.x - z_dot.z * r.y, z_dot.y + z_dot.z * r.x);
                let v_rel = v_pad - v_obj;
                let in_contact = !released && on_face && penetration > 0.0 && penetration < half_l;
                let normal = if in_contact { self.pad.normal_force(penetration, -side * v_rel.dot(&u)) } else { 0.0 };
                let tan = self.pad.tangential(v.bristle(i, k), v_rel.dot(&n), normal);
                out[i][k] = ContactPoint {
                    position: pos,
                    penetration,
                    on_face,
                    force: -side * normal * u + tan.force * n,
                    normal,
                    bristle_rate: tan.rate,
                    jacobian: jc,
                    in_contact,
                    sticking: tan.sticking,
                };
            }
        }
        out
    }

    /// The rest state at the object pose `z0` with each pad pressed by the
    /// preload (module docs of [`super::pad_law`]): the contact forces are the
    /// paper's minimum-norm support of the weight `E⁺ g_z` plus the internal
    /// force `N s` that gives the pads a mean normal force equal to the preload,
    /// each pad's force shared equally by its two ends; each tip sits that far
    /// into its face and each bristle is deflected to carry its share (at most
    /// μ times its normal force).
    pub fn rest_state(&self, z0: &Vector3<f64>, x: &mut [f64]) -> Result<(), PoseError> {
        let grasp = &self.model.grasp;
        let theta = SinCos::of(z0.z);
        let nvec = grasp.internal_force();
        let support = grasp.grasp_matrix_pinv(theta) * self.model.object.gravity_wrench();
        let shift = (self.pad.preload - 0.5 * (support[0] + support[2])) / (0.5 * (nvec[0] + nvec[2]));
        let f = support + nvec * shift;
        let u = Vector3::new(theta.cos, theta.sin, 0.0);
        x[..STATE_DIM].fill(0.0);
        x[6..9].copy_from_slice(z0.as_slice());
        for i in 0..2 {
            let f_i = f[2 * i].max(0.0);
            let depth = f_i / (2.0 * self.pad.stiffness);
            let tip = grasp.tip_pose(i, z0, theta) - side_sign(i) * depth * u;
            let q = self.model.inverse_kinematics(i, &tip)?;
            x[3 * i..3 * i + 3].copy_from_slice(q.as_slice());
            // the object gets −λ_i n from contact i: each end carries half of −λ_i
            let limit = 0.5 * self.pad.friction * f_i;
            let share = (-0.5 * f[2 * i + 1]).clamp(-limit, limit);
            for k in 0..2 {
                x[BRISTLES + 2 * i + k] = share / self.pad.tangential_stiffness;
            }
        }
        Ok(())
    }

    /// Contact i's sliding along its face since the start, m: the pad centre's
    /// coordinate along n relative to the object's centre, minus `Y_i`
    /// (> 0: the pad moved toward +n, i.e. the object slid toward −n).
    fn slip(&self, i: usize, tip: &Vector3<f64>, z: &Vector3<f64>, theta: SinCos) -> f64 {
        let (s, c) = (theta.sin, theta.cos);
        let n = Vector2::new(-s, c);
        Vector2::new(tip.x - z.x, tip.y - z.y).dot(&n) - self.model.grasp.offsets[i]
    }

    /// [`Plant::holds`] from the state's contacts: some pad touches and both are on their faces.
    fn holds_at(&self, x: &[f64], bodies: &Bodies, contacts: &[[ContactPoint; 2]; 2]) -> bool {
        let z = View(x).z();
        let touching = contacts.iter().flatten().any(|c| c.normal > 0.0);
        let half_h = 0.5 * self.model.object.height();
        let on_face = (0..2).all(|i| (self.slip(i, &bodies.tips[i], &z, bodies.theta) + self.model.grasp.offsets[i]).abs() <= half_h);
        touching && on_face
    }

    /// Whether the plant state is finite, as [`Plant::measure`] requires.
    fn check_finite(t: f64, x: &[f64]) -> Result<(), SimError> {
        if !x[..STATE_DIM].iter().all(|v| v.is_finite()) {
            return Err(SimError { t, cause: PoseError::NonFinite { what: "plant state" } });
        }
        Ok(())
    }

    /// The step, s, for this plant under `integrator` from state `x` (the
    /// start), for a scenario that does not set `sim.dt`: RK4 takes the smaller
    /// of 1e-4 s (accurate for the default pads, docs/holding.md) and 0.9 of
    /// its stability bound [`PadPlant::stable_step`] (allocates: set-up
    /// only); ROS2, which treats the pads implicitly and has no stability bound
    /// from them, takes 5e-4 s, where its trajectory stays within 1e-4 m of
    /// fine RK4 in the squeeze's onset and 1e-5 m after (docs/benchmarks.md);
    /// `rosw`, whose sub-steps its error estimate chooses, samples every 1e-3 s.
    pub fn suggested_step(&self, integrator: crate::sim::Integrator, x: &[f64]) -> f64 {
        match integrator {
            crate::sim::Integrator::Rk4 => 1e-4f64.min(0.9 * self.stable_step(x)),
            crate::sim::Integrator::Ros2 => 5e-4,
            // the step between samples; the method's sub-steps follow its error estimate
            crate::sim::Integrator::Rosw => 1e-3,
        }
    }

    /// The largest RK4 step, s, that is stable for the contact at state `x`:
    /// the eigenvalues λ of the linearised arms–pads–object system with every
    /// touching point sticking (`ẍ = −M⁻¹(K x + D ẋ)`, M = blockdiag(H_1, H_2, H_z),
    /// K and D the pads' stiffness and damping mapped through the points'
    /// relative Jacobians; 18×18), and of a sliding bristle (λ = −k_t/c_t), must
    /// each satisfy `|1 + hλ + (hλ)²/2 + (hλ)³/6 + (hλ)⁴/24| ≤ 1`. Gravity and the
    /// controller are left out (they are slow next to the contact). Allocates: for set-up only.
    pub fn stable_step(&self, x: &[f64]) -> f64 {
        let v = View(x);
        let z = v.z();
        let (s, c) = z.z.sin_cos();
        let dirs = [Vector2::new(c, s), Vector2::new(-s, c)];
        let pad = &self.pad;
        let gains = [(pad.stiffness, pad.damping), (pad.tangential_stiffness, pad.tangential_damping)];
        let mut m = DMatrix::<f64>::zeros(9, 9);
        let mut k = DMatrix::<f64>::zeros(9, 9);
        let mut d = DMatrix::<f64>::zeros(9, 9);
        for i in 0..2 {
            m.view_mut((3 * i, 3 * i), (3, 3)).copy_from(&self.model.arms[i].mass_matrix(&v.q(i)));
        }
        m.view_mut((6, 6), (3, 3)).copy_from(&self.model.object.mass_matrix());
        let contacts = self.contacts(x);
        for (i, pad_points) in contacts.iter().enumerate() {
            for p in pad_points.iter().filter(|p| p.on_face && p.penetration > 0.0) {
                let r = p.position - Vector2::new(z.x, z.y);
                // relative velocity of the pad point: J_c q̇_i − (ẋ_o − θ̇ r_y, ẏ_o + θ̇ r_x)
                let mut rel = DMatrix::<f64>::zeros(2, 9);
                rel.view_mut((0, 3 * i), (2, 3)).copy_from(&p.jacobian);
                rel[(0, 6)] = -1.0;
                rel[(1, 7)] = -1.0;
                rel[(0, 8)] = r.y;
                rel[(1, 8)] = -r.x;
                for (dir, (kk, cc)) in dirs.iter().zip(gains) {
                    let row = dir.transpose() * &rel;
                    let outer = row.transpose() * &row;
                    k += &outer * kk;
                    d += &outer * cc;
                }
            }
        }
        let Some(m_inv) = m.try_inverse() else { return 0.0 };
        let mut a = DMatrix::<f64>::zeros(18, 18);
        a.view_mut((0, 9), (9, 9)).fill_with_identity();
        a.view_mut((9, 0), (9, 9)).copy_from(&(-&m_inv * &k));
        a.view_mut((9, 9), (9, 9)).copy_from(&(-&m_inv * &d));
        let mut bound = f64::INFINITY;
        for lambda in a.complex_eigenvalues().iter() {
            bound = bound.min(rk4_stable_step(*lambda));
        }
        if pad.tangential_damping > 0.0 {
            bound = bound.min(rk4_stable_step(Complex::new(-pad.tangential_stiffness / pad.tangential_damping, 0.0)));
        }
        bound
    }
}

/// The largest h with `|R(hλ)| ≤ 1`, R the RK4 amplification factor; ∞ for
/// λ ≈ 0 or where every h is stable. The region is star-shaped about the
/// origin along the rays that matter here, so bisection along the ray is exact.
pub fn rk4_stable_step(lambda: Complex<f64>) -> f64 {
    let amp = |h: f64| {
        let z = lambda * h;
        let r = Complex::new(1.0, 0.0) + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0;
        r.norm()
    };
    let size = lambda.norm();
    if size < 1e-9 || lambda.re > 0.0 {
        // a rigid-body mode (λ ≈ 0), or one no step makes decay: no bound from it
        return f64::INFINITY;
    }
    // |hλ| ≤ 2.8 always bounds the RK4 region (its extent along the real and imaginary axes)
    let (mut lo, mut hi) = (0.0, 3.0 / size);
    if amp(hi) <= 1.0 + 1e-12 {
        return f64::INFINITY;
    }
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if amp(mid) <= 1.0 + 1e-12 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

impl Plant for PadPlant {
    fn state_dim(&self) -> usize {
        STATE_DIM
    }

    fn initial_state(&self, z0: &Vector3<f64>, x: &mut [f64]) -> Result<(), SimError> {
        self.rest_state(z0, x).map_err(|cause| SimError { t: 0.0, cause })?;
        GraspKinematics::measured(self, 0.0, x).map(drop)
    }

    fn measure(&self, t: f64, x: &[f64], kin: &mut GraspKinematics) -> Result<bool, SimError> {
        Self::check_finite(t, x)?;
        let v = View(x);
        let bodies = Bodies::new(&self.model, x);
        let held = self.holds_at(x, &bodies, &self.contacts_at(x, &bodies));
        // Once the object is lost the controller lets go (closed_loop), and the
        // limp arms may pass near a singular pose: that no longer ends the run.
        let threshold = if held { self.sigma_threshold } else { 0.0 };
        kin.set_from_joint_angles(&self.model, &v.z(), &v.z_dot(), &[v.q(0), v.q(1)], &bodies.angles, bodies.theta, threshold)
            .map_err(|cause| SimError { t, cause })?;
        Ok(held)
    }

    /// The pads' forces linearised at `x` ([`super::stiff`]): each point in
    /// contact adds its normal spring and damper along u; a sticking bristle
    /// its spring (on its deflection) and damper along n, and its rate ė = v_t;
    /// a sliding one the friction force ±μ f_n (through f_n's spring and damper)
    /// and its relaxation toward the cone, rate k_t/c_t, as does a free bristle.
    /// The relative-velocity rows are the points' exact Jacobians; the
    /// geometric stiffness (the Jacobians' own variation), gravity and
    /// Coriolis forces are left out: they are slow next to the pads.
    fn stiff_forces(&self, x: &[f64]) -> Option<StiffForces> {
        let bodies = Bodies::new(&self.model, x);
        let contacts = self.contacts_at(x, &bodies);
        let mut mass = SMatrix::<f64, 9, 9>::zeros();
        for i in 0..2 {
            mass.fixed_view_mut::<3, 3>(3 * i, 3 * i).copy_from(&self.model.arms[i].mass_matrix_at(&bodies.angles[i]));
        }
        mass.fixed_view_mut::<3, 3>(6, 6).copy_from(&self.model.object.mass_matrix());
        let mut f = StiffForces::new(mass);
        let (s, c) = (bodies.theta.sin, bodies.theta.cos);
        let (u, n) = (Vector2::new(c, s), Vector2::new(-s, c));
        let o = Vector2::new(x[6], x[7]);
        let pad = &self.pad;
        let (k_t, c_t) = (pad.tangential_stiffness, pad.tangential_damping);
        for i in 0..2 {
            let side = side_sign(i);
            for (k, cp) in contacts[i].iter().enumerate() {
                let e = 2 * i + k;
                let r = cp.position - o;
                // the relative velocity of the point along `dir` is rowᵀ v
                let row = |dir: Vector2<f64>| {
                    let mut a = SVector::<f64, 9>::zeros();
                    for m in 0..3 {
                        a[3 * i + m] = dir.x * cp.jacobian[(0, m)] + dir.y * cp.jacobian[(1, m)];
                    }
                    a[6] = -dir.x;
                    a[7] = -dir.y;
                    a[8] = dir.x * r.y - dir.y * r.x;
                    a
                };
                let (a, b) = (row(u), row(n));
                if cp.normal > 0.0 {
                    let aa = a * a.transpose();
                    f.stiffness += pad.stiffness * aa;
                    f.damping += pad.damping * aa;
                    if cp.sticking {
                        f.internal_force.column_mut(e).copy_from(&(k_t * b));
                        f.damping += c_t * (b * b.transpose());
                        f.internal_v.row_mut(e).copy_from(&b.transpose());
                    } else {
                        // f_t = σ μ f_n, σ the sign of the friction force; δ's gradient is −s_i a
                        let coef = -cp.force.dot(&n).signum() * pad.friction * side;
                        let ba = b * a.transpose();
                        f.stiffness += (coef * pad.stiffness) * ba;
                        f.damping += (coef * pad.damping) * ba;
                        if c_t > 0.0 {
                            f.internal_p.row_mut(e).copy_from(&((coef * pad.stiffness / c_t) * a.transpose()));
                            f.internal_v.row_mut(e).copy_from(&((coef * pad.damping / c_t) * a.transpose()));
                            f.relaxation[e] = k_t / c_t;
                        }
                    }
                } else if c_t > 0.0 {
                    f.relaxation[e] = k_t / c_t;
                }
            }
        }
        Some(f)
    }

    /// q and z (m, rad) and the bristles (m) at 1, their rates at 1e3, the
    /// time since the release left out ([`Plant::error_scale`]).
    fn error_scale(&self, scale: &mut [f64]) {
        scale[..RATES].fill(1.0);
        scale[RATES..BRISTLES].fill(1e3);
        scale[BRISTLES..RELEASED].fill(1.0);
        scale[RELEASED] = 0.0;
    }

    fn joint_state(&self, x: &[f64], _kin: &GraspKinematics) -> ([Vector3<f64>; 2], [Vector3<f64>; 2]) {
        let v = View(x);
        ([v.q(0), v.q(1)], [v.q_dot(0), v.q_dot(1)])
    }

    fn derivative(&self, t: f64, x: &[f64], kin: &GraspKinematics, tau: &Vector6<f64>, dxdt: &mut [f64], out: &mut PlantOutputs) -> Result<(), SimError> {
        let v = View(x);
        let z = v.z();
        let o = Vector2::new(z.x, z.y);
        let bodies = Bodies::of_measurement(&self.model, x, kin);
        let contacts = self.contacts_at(x, &bodies);
        let obj = &self.model.object;
        let mut wrench_on_object = -obj.gravity_wrench();
        let mut resultant = Vector3::zeros();
        let mut touching = false;
        dxdt[..RATES].copy_from_slice(&x[RATES..BRISTLES]);
        for i in 0..2 {
            let arm = &self.model.arms[i];
            let ang = &bodies.angles[i];
            let q_dot = v.q_dot(i);
            let tip = bodies.tips[i];
            let p = Vector2::new(tip.x, tip.y);
            let mut gen = Vector3::new(tau[3 * i], tau[3 * i + 1], tau[3 * i + 2]) - arm.coriolis_torque_at(ang, &q_dot) - arm.gravity_torque_at(ang);
            let mut pad_force = Vector2::zeros();
            let mut pad_moment = 0.0;
            for (k, cp) in contacts[i].iter().enumerate() {
                gen -= cp.jacobian.transpose() * cp.force;
                let about_centre = Vector3::new(cp.force.x, cp.force.y, cross(&(cp.position - o), &cp.force));
                resultant += about_centre;
                pad_force += cp.force;
                pad_moment += cross(&(cp.position - p), &cp.force);
                dxdt[BRISTLES + 2 * i + k] = cp.bristle_rate;
                touching |= cp.normal > 0.0;
            }
            let q_ddot = arm.mass_matrix_at(ang).cholesky().map(|c| c.solve(&gen)).unwrap_or_else(|| Vector3::repeat(f64::NAN));
            dxdt[RATES + 3 * i..RATES + 3 * i + 3].copy_from_slice(q_ddot.as_slice());
            out.wrench[i] = paper_wrench(i, bodies.theta, &Vector3::new(pad_force.x, pad_force.y, pad_moment));
            out.slip[i] = self.slip(i, &tip, &z, bodies.theta);
            let deepest = contacts[i][0].penetration.max(contacts[i][1].penetration);
            out.gap[i] = (-deepest).max(0.0);
        }
        wrench_on_object += resultant;
        let hz = obj.mass_matrix();
        let z_ddot = Vector3::new(wrench_on_object.x / hz[(0, 0)], wrench_on_object.y / hz[(1, 1)], wrench_on_object.z / hz[(2, 2)]);
        dxdt[RATES + 6..RATES + 9].copy_from_slice(z_ddot.as_slice());
        if !dxdt[..STATE_DIM].iter().all(|d| d.is_finite()) {
            return Err(SimError { t, cause: PoseError::NonFinite { what: "pad plant acceleration" } });
        }
        let half_h = 0.5 * obj.height();
        let on_face = (0..2).all(|i| (out.slip[i] + self.model.grasp.offsets[i]).abs() <= half_h);
        out.z_ddot = z_ddot;
        out.resultant = resultant;
        out.friction_coefficient = [self.pad.friction; 2];
        out.pad_half_width = self.pad.half_width;
        out.held = on_face && touching;
        dxdt[RELEASED] = if out.held { 0.0 } else { 1.0 };
        Ok(())
    }

    fn energy(&self, x: &[f64]) -> Result<f64, SimError> {
        let v = View(x);
        let z = v.z();
        let mut e = self.model.object.energy(z.y, &v.z_dot());
        for i in 0..2 {
            let arm = &self.model.arms[i];
            e += arm.kinetic_energy(&v.q(i), &v.q_dot(i)) + arm.potential_energy(&v.q(i));
        }
        let contacts = self.contacts(x);
        let released = x[RELEASED] > 0.0;
        for i in 0..2 {
            for k in 0..2 {
                let p = &contacts[i][k];
                let delta = if !released && p.on_face && p.penetration < self.model.grasp.half_width { p.penetration.max(0.0) } else { 0.0 };
                e += self.pad.energy(delta, v.bristle(i, k));
            }
        }
        Ok(e)
    }
}
