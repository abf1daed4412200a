//! What a digital controller measures (`[sensors]`; docs/model.md, *Sampled
//! control and sensors*), sampled at the control instants t_k = k T:
//!
//! * joint encoders of N counts per revolution quantise q to Δ = 2π/N,
//!   `q_m = Δ round((q + n_q)/Δ)`, after additive white noise n_q ~ N(0, σ_q²);
//! * q̇ is `exact`, or the backward difference `(q_m,k − q_m,k−1)/T` through a
//!   first-order low-pass of cut-off f_c, `y_k = y_k−1 + α (v_k − y_k−1)`,
//!   α = 1 − exp(−2π f_c T) (the exact discretisation of `τ_f ẏ = v − y` under
//!   a held input), y_0 = 0 (the arms start at rest);
//! * the object pose is `exact`, from `kinematics` (forward kinematics of the
//!   measured q through the rigid grasp: each tip gives z_i = p_i − r_i(θ_i),
//!   θ_i = φ_i − α_i, ż_i = G_i⁻¹ J_i q̇_i, and the pose is the mean of the two
//!   arms' — encoders only, no force sensor), or an external `tracker` with
//!   its own white noise per axis and a latency of L samples (its ż is the
//!   delayed true ż with `velocity = "exact"`, else the filtered difference of
//!   its poses);
//! * the whole measurement can be delayed by D samples (held at the first
//!   sample until then).
//!
//! Noise sample k of stream s is [`crate::random::normal`]`(seed, s, k)`:
//! streams 0–5 are the joints (arm 1's three, then arm 2's), 6–8 the tracker's x, y, θ.
//! Everything is preallocated: measuring does not allocate.

use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

use crate::arm::LinkTrig;
use crate::error::{non_negative, positive, ParamError, PoseError};
use crate::linalg::SinCos;
use crate::model::{DualArm, GraspKinematics};
use crate::random::normal;
use crate::sim::sampled::Observation;

/// How q̇ is obtained.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum VelocitySource {
    /// The true joint rates.
    #[default]
    Exact,
    /// Backward difference of the measured q, low-passed at `velocity_cutoff`.
    Filtered,
}

/// Where the object pose comes from.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum PoseSource {
    /// The true pose and velocity.
    #[default]
    Exact,
    /// Forward kinematics of the measured joints through the rigid grasp.
    Kinematics,
    /// An external tracker with noise and latency.
    Tracker,
}

/// `[sensors]`: every field optional; the defaults measure exactly.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SensorSpec {
    /// N, encoder counts per revolution (quantises q to 2π/N); absent: no quantisation.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub encoder_counts: Option<u64>,
    /// σ_q, standard deviation of the white noise on each q, rad; absent: none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub q_noise: Option<f64>,
    /// "exact" or "filtered" (backward difference + first-order low-pass).
    #[serde(default)]
    pub velocity: VelocitySource,
    /// f_c, the low-pass cut-off of the velocity filter, Hz (needed by "filtered").
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub velocity_cutoff: Option<f64>,
    /// "exact", "kinematics" or "tracker".
    #[serde(default)]
    pub pose: PoseSource,
    /// The tracker's noise standard deviation per axis (x m, y m, θ rad).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tracker_noise: Option<[f64; 3]>,
    /// The tracker's latency, samples.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tracker_latency: Option<usize>,
    /// Delay of the whole measurement, samples (0).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub delay: usize,
}

fn is_zero(n: &usize) -> bool {
    *n == 0
}

impl SensorSpec {
    /// The per-sample gain α of the velocity low-pass at period `period`
    /// when the object's measured velocity comes through it (q̇ filtered and
    /// the pose not exact): then ż lags the true one by about
    /// `(1 − α)/α + 1/2` samples. None when ż is not lagged (or the cut-off is not valid).
    pub fn velocity_lag_alpha(&self, period: f64) -> Option<f64> {
        match (self.velocity, self.pose, self.velocity_cutoff) {
            (VelocitySource::Filtered, PoseSource::Kinematics | PoseSource::Tracker, Some(fc)) if fc.is_finite() && fc > 0.0 => {
                Some(1.0 - (-std::f64::consts::TAU * fc * period).exp())
            }
            _ => None,
        }
    }
}

/// A measurement: what the controller believes the state is.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Measurement {
    /// Measured joint angles, rad.
    pub q: [Vector3<f64>; 2],
    /// Measured joint rates, rad/s.
    pub q_dot: [Vector3<f64>; 2],
    /// Measured object pose, m and rad.
    pub z: Vector3<f64>,
    /// Measured object velocity, m/s and rad/s.
    pub z_dot: Vector3<f64>,
}

/// The controller's kinematic state (its rigid-grasp model) from a
/// measurement: J_i and the link angles from the measured q, the grasp maps
/// from the measured z, and `q̇_i = A_i ż` as the rigid grasp implies
/// ([`GraspKinematics::set_from_joint_angles`]). Fails where a measured J_i is
/// singular below `sigma_threshold`.
pub fn measurement_kinematics(model: &DualArm, m: &Measurement, sigma_threshold: f64, kin: &mut GraspKinematics) -> Result<(), PoseError> {
    if !(m.q.iter().chain(&m.q_dot).chain([&m.z, &m.z_dot]).all(|v| v.iter().all(|x| x.is_finite()))) {
        return Err(PoseError::NonFinite { what: "measurement" });
    }
    let trig = [LinkTrig::of(&m.q[0]), LinkTrig::of(&m.q[1])];
    kin.set_from_joint_angles(model, &m.z, &m.z_dot, &m.q, &trig, SinCos::of(m.z.z), sigma_threshold)
}

/// The object pose and velocity from the joints alone (module docs): the mean
/// of what each arm's tip implies through the rigid grasp.
pub fn pose_from_kinematics(model: &DualArm, q: &[Vector3<f64>; 2], q_dot: &[Vector3<f64>; 2]) -> (Vector3<f64>, Vector3<f64>) {
    let mut z = Vector3::zeros();
    let mut z_dot = Vector3::zeros();
    for i in 0..2 {
        let arm = &model.arms[i];
        let tip = arm.tip_pose(&q[i]);
        let theta = tip.z - model.grasp.tip_angles[i];
        let r = model.grasp.contact_offset(i, SinCos::of(theta));
        z += Vector3::new(tip.x - r.x, tip.y - r.y, theta);
        let twist = arm.jacobian(&q[i]) * q_dot[i];
        let g_inv = Matrix3::new(1.0, 0.0, r.y, 0.0, 1.0, -r.x, 0.0, 0.0, 1.0);
        z_dot += g_inv * twist;
    }
    (0.5 * z, 0.5 * z_dot)
}

/// Validated sensors with their filter states and delay lines.
#[derive(Debug, Clone)]
pub struct Sensors {
    spec: SensorSpec,
    seed: u64,
    period: f64,
    /// Encoder resolution Δ, rad (0: none).
    resolution: f64,
    alpha: f64,
    k: u64,
    prev_q: [Vector3<f64>; 2],
    q_dot_filter: [Vector3<f64>; 2],
    prev_pose: Vector3<f64>,
    pose_filter: Vector3<f64>,
    /// The true (z, ż) of the last L + 1 samples (the tracker's latency).
    tracker_line: Vec<(Vector3<f64>, Vector3<f64>)>,
    /// The last D + 1 measurements (the delay).
    delay_line: Vec<Measurement>,
}

/// Noise stream of joint j (0..6).
pub const JOINT_STREAM: u64 = 0;
/// Noise stream of the tracker's axis a (6..9).
pub const TRACKER_STREAM: u64 = 6;

impl Sensors {
    /// Validates `spec` for control period `period` (s) and noise seed `seed`.
    pub fn new(spec: &SensorSpec, seed: u64, period: f64) -> Result<Self, ParamError> {
        let resolution = match spec.encoder_counts {
            None => 0.0,
            Some(0) => return Err(ParamError::new("sensors.encoder_counts", 0, "a whole number of counts per revolution >= 1")),
            Some(n) => std::f64::consts::TAU / n as f64,
        };
        if let Some(s) = spec.q_noise {
            non_negative("sensors.q_noise", s, "rad")?;
        }
        let alpha = match (spec.velocity, spec.velocity_cutoff) {
            (VelocitySource::Filtered, None) => {
                return Err(ParamError::new("sensors.velocity_cutoff", "(absent)", "a cut-off in Hz for sensors.velocity = \"filtered\""));
            }
            (_, Some(fc)) => 1.0 - (-std::f64::consts::TAU * positive("sensors.velocity_cutoff", fc, "Hz")? * period).exp(),
            (VelocitySource::Exact, None) => 1.0,
        };
        let tracker = spec.tracker_noise.is_some() || spec.tracker_latency.is_some();
        if tracker && spec.pose != PoseSource::Tracker {
            let key = if spec.tracker_noise.is_some() { "sensors.tracker_noise" } else { "sensors.tracker_latency" };
            return Err(ParamError::new(key, "(given)", "sensors.pose = \"tracker\" (it describes the tracker)"));
        }
        if let Some(n) = spec.tracker_noise {
            for (i, s) in n.iter().enumerate() {
                non_negative(&format!("sensors.tracker_noise[{i}]"), *s, if i < 2 { "m" } else { "rad" })?;
            }
        }
        const MAX_LINE: usize = 100_000;
        for (key, n) in [("sensors.tracker_latency", spec.tracker_latency.unwrap_or(0)), ("sensors.delay", spec.delay)] {
            if n > MAX_LINE {
                return Err(ParamError::new(key, n, format!("at most {MAX_LINE} samples")));
            }
        }
        Ok(Self {
            spec: *spec,
            seed,
            period,
            resolution,
            alpha,
            k: 0,
            prev_q: Default::default(),
            q_dot_filter: Default::default(),
            prev_pose: Vector3::zeros(),
            pose_filter: Vector3::zeros(),
            tracker_line: vec![(Vector3::zeros(), Vector3::zeros()); spec.tracker_latency.unwrap_or(0) + 1],
            delay_line: vec![Measurement::default(); spec.delay + 1],
        })
    }

    /// The specification.
    pub fn spec(&self) -> &SensorSpec {
        &self.spec
    }

    /// Encoder resolution Δ = 2π/N, rad (0 without quantisation).
    pub fn resolution(&self) -> f64 {
        self.resolution
    }

    /// Back to the state before the first sample.
    pub fn reset(&mut self) {
        self.k = 0;
    }

    fn delayed<T: Copy>(line: &mut [T], k: u64, value: T) -> T {
        let n = line.len() as u64;
        line[(k % n) as usize] = value;
        if k == 0 {
            line.fill(value);
        }
        line[((k + 1) % n) as usize]
    }

    /// The measurement of sample k (the next one: samples are taken in order)
    /// of the true state `obs`; `model` gives the kinematics for `pose = "kinematics"`.
    pub fn measure(&mut self, obs: &Observation, model: &DualArm) -> Measurement {
        let k = self.k;
        self.k += 1;
        let s = &self.spec;
        let mut q = obs.q;
        for i in 0..2 {
            for j in 0..3 {
                let mut v = q[i][j];
                if let Some(sd) = s.q_noise {
                    v += sd * normal(self.seed, JOINT_STREAM + (3 * i + j) as u64, k);
                }
                if self.resolution > 0.0 {
                    v = self.resolution * (v / self.resolution).round();
                }
                q[i][j] = v;
            }
        }
        let q_dot = match s.velocity {
            VelocitySource::Exact => obs.q_dot,
            VelocitySource::Filtered => {
                for i in 0..2 {
                    let v = if k == 0 { Vector3::zeros() } else { (q[i] - self.prev_q[i]) / self.period };
                    self.q_dot_filter[i] += self.alpha * (v - self.q_dot_filter[i]);
                }
                self.q_dot_filter
            }
        };
        self.prev_q = q;
        let (z, z_dot) = match s.pose {
            PoseSource::Exact => (obs.z, obs.z_dot),
            PoseSource::Kinematics => pose_from_kinematics(model, &q, &q_dot),
            PoseSource::Tracker => {
                let (z_true, z_dot_true) = Self::delayed(&mut self.tracker_line, k, (obs.z, obs.z_dot));
                let mut z = z_true;
                if let Some(sd) = s.tracker_noise {
                    for a in 0..3 {
                        z[a] += sd[a] * normal(self.seed, TRACKER_STREAM + a as u64, k);
                    }
                }
                let z_dot = match s.velocity {
                    VelocitySource::Exact => z_dot_true,
                    VelocitySource::Filtered => {
                        let v = if k == 0 { Vector3::zeros() } else { (z - self.prev_pose) / self.period };
                        self.pose_filter += self.alpha * (v - self.pose_filter);
                        self.pose_filter
                    }
                };
                self.prev_pose = z;
                (z, z_dot)
            }
        };
        Self::delayed(&mut self.delay_line, k, Measurement { q, q_dot, z, z_dot })
    }
}
