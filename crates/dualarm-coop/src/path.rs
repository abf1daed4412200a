//! The planned path of the object in SE(3): a rest-to-rest quintic in
//! translation and in rotation about one fixed axis (the spatial form of the
//! paper's section 4 path; docs/spatial-cooperation.md#the-path).
//!
//! With `σ(t) = 10 s³ − 15 s⁴ + 6 s⁵`, `s = t / T` (held at 1 after T):
//! `p_d = p₀ + σ (p_f − p₀)`, `R_d = R₀ exp(σ [a])` with `a = log(R₀ᵀ R_f)`.
//! Since `exp(σ [a]) a = a`, the angular velocity in world axes is
//! `ω_d = σ̇ R₀ a` and `ω̇_d = σ̈ R₀ a`.

use dualarm::error::{positive, ParamError};
use dualarm_spatial::Se3;
use nalgebra::{Vector3, Vector6};

use crate::so3;

/// The desired pose, twist `(ṗ_d, ω_d)` and acceleration `(p̈_d, ω̇_d)` at one instant (world axes).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SpatialReference {
    /// The desired pose of the object's centre.
    pub pose: Se3,
    /// `ν_d = (ṗ_d, ω_d)`, m/s and rad/s.
    pub twist: Vector6<f64>,
    /// `ν̇_d = (p̈_d, ω̇_d)`, m/s² and rad/s².
    pub accel: Vector6<f64>,
}

/// A rest-to-rest quintic from `start` to `end` over `duration` seconds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpatialQuintic {
    start: Se3,
    end: Se3,
    axis: Vector3<f64>,
    duration: f64,
}

impl SpatialQuintic {
    /// Validates the duration (s) and builds the path.
    pub fn new(start: Se3, end: Se3, duration: f64) -> Result<Self, ParamError> {
        positive("trajectory.duration", duration, "s")?;
        let axis = so3::log(&(start.rotation.transpose() * end.rotation));
        Ok(Self { start, end, axis, duration })
    }

    /// The start pose.
    pub fn start(&self) -> Se3 {
        self.start
    }
    /// The end pose.
    pub fn end(&self) -> Se3 {
        self.end
    }
    /// T, s.
    pub fn duration(&self) -> f64 {
        self.duration
    }
    /// The rotation from start to end, `log(R₀ᵀ R_f)` (body axes), rad.
    pub fn rotation(&self) -> Vector3<f64> {
        self.axis
    }

    /// The reference at `t` (held at the ends outside `[0, T]`).
    pub fn at(&self, t: f64) -> SpatialReference {
        let big_t = self.duration;
        let (sigma, d1, d2) = if t <= 0.0 {
            (0.0, 0.0, 0.0)
        } else if t >= big_t {
            (1.0, 0.0, 0.0)
        } else {
            let s = t / big_t;
            let (s2, s3) = (s * s, s * s * s);
            (
                10.0 * s3 - 15.0 * s3 * s + 6.0 * s3 * s2,
                (30.0 * s2 - 60.0 * s3 + 30.0 * s2 * s2) / big_t,
                (60.0 * s - 180.0 * s2 + 120.0 * s3) / (big_t * big_t),
            )
        };
        let dp = self.end.translation - self.start.translation;
        let rotation = if sigma == 1.0 { self.end.rotation } else { self.start.rotation * so3::exp(&(self.axis * sigma)) };
        let w = self.start.rotation * self.axis;
        let pose = Se3::new(rotation, self.start.translation + dp * sigma);
        let twist = Vector6::new(dp.x * d1, dp.y * d1, dp.z * d1, w.x * d1, w.y * d1, w.z * d1);
        let accel = Vector6::new(dp.x * d2, dp.y * d2, dp.z * d2, w.x * d2, w.y * d2, w.z * d2);
        SpatialReference { pose, twist, accel }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_twist_and_acceleration_are_the_derivatives_of_the_pose() {
        let start = Se3::new(so3::exp(&Vector3::new(0.1, 0.2, -0.3)), Vector3::new(0.5, 0.0, 0.4));
        let end = Se3::new(so3::exp(&Vector3::new(-0.2, 0.4, 0.5)), Vector3::new(0.6, 0.1, 0.5));
        let path = SpatialQuintic::new(start, end, 2.0).unwrap();
        let h = 1e-5;
        for t in [0.3, 1.0, 1.7] {
            let (a, b, c) = (path.at(t - h), path.at(t), path.at(t + h));
            let w = so3::log(&(c.pose.rotation * a.pose.rotation.transpose())) / (2.0 * h);
            let v = (c.pose.translation - a.pose.translation) / (2.0 * h);
            let twist = Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z);
            assert!((twist - b.twist).norm() < 1e-8, "{t}: {twist:?} vs {:?}", b.twist);
            assert!(((c.twist - a.twist) / (2.0 * h) - b.accel).norm() < 1e-6);
        }
        assert_eq!(path.at(5.0).pose, end);
        assert_eq!(path.at(-1.0).pose, start);
        assert!((path.at(2.0 - 1e-12).pose.rotation - end.rotation).abs().max() < 1e-10);
    }
}
