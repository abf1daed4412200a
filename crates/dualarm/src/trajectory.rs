//! The planned path of the object: a rest-to-rest quintic in `(x, y, θ)`
//! (the paper's section 4 trajectory, unrounded; docs/model.md#the-reference-scenario).
//!
//! `z_d(t) = z0 + (zf − z0) (10 s³ − 15 s⁴ + 6 s⁵)`, `s = t / T`, held at `zf` after `T`.

use nalgebra::Vector3;

use crate::error::{finite, positive, ParamError};

/// Desired pose, velocity and acceleration at one instant.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Reference {
    /// z_d = (x_d, y_d, θ_d).
    pub z: Vector3<f64>,
    /// ż_d.
    pub z_dot: Vector3<f64>,
    /// z̈_d.
    pub z_ddot: Vector3<f64>,
}

/// A rest-to-rest quintic from `z0` to `zf` over `T` seconds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quintic {
    z0: Vector3<f64>,
    zf: Vector3<f64>,
    duration: f64,
}

impl Quintic {
    /// Validates and builds the path (`duration` = T > 0, s).
    pub fn new(z0: Vector3<f64>, zf: Vector3<f64>, duration: f64) -> Result<Self, ParamError> {
        for i in 0..3 {
            finite(&format!("trajectory.start[{i}]"), z0[i], "m or rad")?;
            finite(&format!("trajectory.end[{i}]"), zf[i], "m or rad")?;
        }
        positive("trajectory.duration", duration, "s")?;
        Ok(Self { z0, zf, duration })
    }

    /// Start pose.
    pub fn start(&self) -> Vector3<f64> {
        self.z0
    }
    /// End pose.
    pub fn end(&self) -> Vector3<f64> {
        self.zf
    }
    /// T, s.
    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// The reference at time `t` (held at the end pose for `t ≥ T`, at the start for `t ≤ 0`).
    pub fn at(&self, t: f64) -> Reference {
        let big_t = self.duration;
        let s = (t / big_t).clamp(0.0, 1.0);
        let (p, dp, ddp) = if t <= 0.0 || t >= big_t {
            (if t >= big_t { 1.0 } else { 0.0 }, 0.0, 0.0)
        } else {
            let s2 = s * s;
            let s3 = s2 * s;
            (s3 * (10.0 - 15.0 * s + 6.0 * s2), 30.0 * s2 * (1.0 - 2.0 * s + s2) / big_t, 60.0 * s * (1.0 - 3.0 * s + 2.0 * s2) / (big_t * big_t))
        };
        let d = self.zf - self.z0;
        Reference { z: self.z0 + d * p, z_dot: d * dp, z_ddot: d * ddp }
    }
}

/// A periodic path `z_d(t) = c + a ⊙ (1 − cos ω t)`: starts at `c` at rest and
/// keeps accelerating in every axis, so it excites the object model's
/// parameters persistently (docs/model.md#what-the-stability-argument-does-and-does-not-give: a test of σ̂₀'s convergence).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Oscillation {
    centre: Vector3<f64>,
    amplitude: Vector3<f64>,
    omega: f64,
}

impl Oscillation {
    /// `omega` ω > 0, rad/s; `amplitude` a per axis, m and rad.
    pub fn new(centre: Vector3<f64>, amplitude: Vector3<f64>, omega: f64) -> Result<Self, ParamError> {
        for i in 0..3 {
            finite(&format!("trajectory.start[{i}]"), centre[i], "m or rad")?;
            finite(&format!("trajectory.amplitude[{i}]"), amplitude[i], "m or rad")?;
        }
        positive("trajectory.omega", omega, "rad/s")?;
        Ok(Self { centre, amplitude, omega })
    }

    /// The reference at time `t`.
    pub fn at(&self, t: f64) -> Reference {
        let (s, c) = (self.omega * t).sin_cos();
        let w = self.omega;
        Reference { z: self.centre + self.amplitude * (1.0 - c), z_dot: self.amplitude * (w * s), z_ddot: self.amplitude * (w * w * c) }
    }
}

/// A short identification motion about a pose before the path
/// (`trajectory.excitation`; docs/payload.md): on each axis
/// `a_i w(t) sin(2π n_i t / T_e)`, `w = sin²(π t / T_e)`, for 0 ≤ t ≤ T_e.
/// The window makes it rest-to-rest to the acceleration (w, ẇ vanish at both
/// ends, and with whole cycles n_i so does the sine), so the path that follows
/// starts from rest.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Excitation {
    centre: Vector3<f64>,
    amplitude: Vector3<f64>,
    cycles: [u32; 3],
    duration: f64,
}

impl Excitation {
    /// About `centre`; `amplitude` a_i (m, m, rad), `cycles` n_i ≥ 1 per axis, `duration` T_e > 0 (s).
    pub fn new(centre: Vector3<f64>, amplitude: Vector3<f64>, cycles: [u32; 3], duration: f64) -> Result<Self, ParamError> {
        for i in 0..3 {
            finite(&format!("trajectory.excitation.amplitude[{i}]"), amplitude[i], "m or rad")?;
            if cycles[i] == 0 {
                return Err(ParamError::new(format!("trajectory.excitation.cycles[{i}]"), 0, "a whole number of cycles >= 1 (the motion ends at rest)"));
            }
        }
        positive("trajectory.excitation.duration", duration, "s")?;
        Ok(Self { centre, amplitude, cycles, duration })
    }

    /// T_e, s.
    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// The reference at `t` (the centre at rest outside [0, T_e]).
    pub fn at(&self, t: f64) -> Reference {
        if t <= 0.0 || t >= self.duration {
            return Reference { z: self.centre, ..Default::default() };
        }
        let k = std::f64::consts::PI / self.duration;
        let (sw, cw) = (k * t).sin_cos();
        // w = sin², ẇ = 2k sin cos, ẅ = 2k² (cos² − sin²)
        let (w, wd, wdd) = (sw * sw, 2.0 * k * sw * cw, 2.0 * k * k * (cw * cw - sw * sw));
        let mut r = Reference { z: self.centre, ..Default::default() };
        for i in 0..3 {
            let om = 2.0 * k * self.cycles[i] as f64;
            let (s, c) = (om * t).sin_cos();
            let a = self.amplitude[i];
            r.z[i] += a * w * s;
            r.z_dot[i] = a * (wd * s + w * om * c);
            r.z_ddot[i] = a * (wdd * s + 2.0 * wd * om * c - w * om * om * s);
        }
        r
    }
}

/// Any planned path a closed loop can follow.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Path {
    /// The paper's rest-to-rest quintic.
    Quintic(Quintic),
    /// A persistently exciting oscillation.
    Oscillation(Oscillation),
    /// An identification motion at the quintic's start, then the quintic (shifted by T_e).
    Excited(Excitation, Quintic),
}

impl Path {
    /// The reference at time `t`.
    #[inline]
    pub fn at(&self, t: f64) -> Reference {
        match self {
            Path::Quintic(q) => q.at(t),
            Path::Oscillation(o) => o.at(t),
            Path::Excited(e, q) => {
                if t < e.duration() {
                    e.at(t)
                } else {
                    q.at(t - e.duration())
                }
            }
        }
    }

    /// The pose at t = 0.
    pub fn start(&self) -> Vector3<f64> {
        self.at(0.0).z
    }
}

impl From<Quintic> for Path {
    fn from(q: Quintic) -> Self {
        Path::Quintic(q)
    }
}

impl From<Oscillation> for Path {
    fn from(o: Oscillation) -> Self {
        Path::Oscillation(o)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_paper_coefficients_and_is_rest_to_rest() {
        let q = Quintic::new(Vector3::new(0.54, 1.4, 0.0), Vector3::new(1.2, 1.9, std::f64::consts::PI / 9.0), 2.05902).unwrap();
        // the paper's printed x(t) = 0.54 + 0.7561 t³ − 0.5508 t⁴ + 0.107 t⁵ (rounded)
        for t in [0.3f64, 1.0, 1.7] {
            let x = 0.54 + 0.7561 * t * t * t - 0.5508 * t.powi(4) + 0.107 * t.powi(5);
            assert!((q.at(t).z.x - x).abs() < 2e-3, "t={t}");
        }
        let osc = Oscillation::new(Vector3::new(0.6, 1.5, 0.0), Vector3::new(0.05, 0.1, 0.2), 3.0).unwrap();
        for t in [0.0, 0.4, 2.2] {
            let h = 1e-6;
            assert!(((osc.at(t + h).z - osc.at(t - h).z) / (2.0 * h) - osc.at(t).z_dot).norm() < 1e-8);
            assert!(((osc.at(t + h).z_dot - osc.at(t - h).z_dot) / (2.0 * h) - osc.at(t).z_ddot).norm() < 1e-7);
        }
        assert_eq!(osc.at(0.0).z_dot.norm(), 0.0);
        let ex = Excitation::new(Vector3::new(0.54, 1.4, 0.0), Vector3::new(0.02, 0.03, 0.2), [1, 2, 3], 1.5).unwrap();
        for t in [0.1, 0.7, 1.3] {
            let h = 1e-6;
            assert!(((ex.at(t + h).z - ex.at(t - h).z) / (2.0 * h) - ex.at(t).z_dot).norm() < 1e-8);
            assert!(((ex.at(t + h).z_dot - ex.at(t - h).z_dot) / (2.0 * h) - ex.at(t).z_ddot).norm() < 1e-6);
        }
        // rest-to-rest to the acceleration at both ends, so the path after it starts at rest
        for t in [1e-9, 1.5 - 1e-9] {
            let r = ex.at(t);
            assert!((r.z - Vector3::new(0.54, 1.4, 0.0)).norm() < 1e-12 && r.z_dot.norm() < 1e-7 && r.z_ddot.norm() < 1e-6, "{t}: {r:?}");
        }
        let end = q.at(2.05902);
        assert!((end.z - Vector3::new(1.2, 1.9, std::f64::consts::PI / 9.0)).norm() < 1e-12);
        assert!(end.z_dot.norm() < 1e-12 && q.at(0.0).z_dot.norm() == 0.0);
        // velocity and acceleration are the derivatives of the pose
        let h = 1e-6;
        for &t in &[0.2, 1.0, 1.9] {
            let fd = (q.at(t + h).z - q.at(t - h).z) / (2.0 * h);
            assert!((fd - q.at(t).z_dot).norm() < 1e-8);
            let fdd = (q.at(t + h).z_dot - q.at(t - h).z_dot) / (2.0 * h);
            assert!((fdd - q.at(t).z_ddot).norm() < 1e-7);
        }
    }
}
