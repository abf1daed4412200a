//! Spatial motion and force vectors, linear part first (Pinocchio's order).
//!
//! A [`Motion`] `m = (v, ω)` is a twist (velocity or acceleration) of a body
//! expressed in a frame: `v` is the velocity of the body-fixed point at that
//! frame's origin, `ω` the angular velocity (Featherstone 2008, §2.2, whose
//! order is `(ω, v)`: swap the halves to read his formulas). A [`Force`]
//! `f = (f, n)` is a wrench: force `f`, moment `n` about the frame's origin.
//! Their pairing `m · f = v·f + ω·n` is power (docs/spatial.md#conventions).

use nalgebra::{Vector3, Vector6};

use crate::small::{add, cross, dot, scale, sub};

/// A spatial motion vector (twist), `(v, ω)`: m/s and rad/s, or m/s² and rad/s².
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Motion {
    /// `v`: velocity of the point at the frame's origin, m/s (or m/s²).
    pub linear: Vector3<f64>,
    /// `ω`: angular velocity, rad/s (or rad/s²).
    pub angular: Vector3<f64>,
}

/// A spatial force vector (wrench), `(f, n)`: N and N m.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Force {
    /// `f`: force, N.
    pub linear: Vector3<f64>,
    /// `n`: moment about the frame's origin, N m.
    pub angular: Vector3<f64>,
}

impl Motion {
    /// The zero motion.
    pub fn zero() -> Self {
        Self::default()
    }
    /// `(v, ω)`.
    pub fn new(linear: Vector3<f64>, angular: Vector3<f64>) -> Self {
        Self { linear, angular }
    }
    /// From a 6-vector `(v, ω)`.
    pub fn from_vector(x: &Vector6<f64>) -> Self {
        Self { linear: Vector3::new(x[0], x[1], x[2]), angular: Vector3::new(x[3], x[4], x[5]) }
    }
    /// As a 6-vector `(v, ω)`.
    pub fn to_vector(&self) -> Vector6<f64> {
        Vector6::new(self.linear.x, self.linear.y, self.linear.z, self.angular.x, self.angular.y, self.angular.z)
    }
    /// Motion cross product `self × m` (Featherstone eq. 2.31):
    /// `(ω × v_m + v × ω_m, ω × ω_m)`.
    #[inline]
    pub fn cross(&self, m: &Motion) -> Motion {
        Motion { linear: add(&cross(&self.angular, &m.linear), &cross(&self.linear, &m.angular)), angular: cross(&self.angular, &m.angular) }
    }
    /// Force cross product `self ×* f` (Featherstone eq. 2.32):
    /// `(ω × f, ω × n + v × f)`.
    #[inline]
    pub fn cross_force(&self, f: &Force) -> Force {
        Force { linear: cross(&self.angular, &f.linear), angular: add(&cross(&self.angular, &f.angular), &cross(&self.linear, &f.linear)) }
    }
    /// Power `v·f + ω·n`, W.
    #[inline]
    pub fn dot(&self, f: &Force) -> f64 {
        dot(&self.linear, &f.linear) + dot(&self.angular, &f.angular)
    }
}

impl Force {
    /// The zero wrench.
    pub fn zero() -> Self {
        Self::default()
    }
    /// `(f, n)`.
    pub fn new(linear: Vector3<f64>, angular: Vector3<f64>) -> Self {
        Self { linear, angular }
    }
    /// As a 6-vector `(f, n)`.
    pub fn to_vector(&self) -> Vector6<f64> {
        Vector6::new(self.linear.x, self.linear.y, self.linear.z, self.angular.x, self.angular.y, self.angular.z)
    }
}

macro_rules! linear_ops {
    ($t:ident) => {
        impl std::ops::Add for $t {
            type Output = $t;
            #[inline]
            fn add(self, o: $t) -> $t {
                $t { linear: add(&self.linear, &o.linear), angular: add(&self.angular, &o.angular) }
            }
        }
        impl std::ops::Sub for $t {
            type Output = $t;
            #[inline]
            fn sub(self, o: $t) -> $t {
                $t { linear: sub(&self.linear, &o.linear), angular: sub(&self.angular, &o.angular) }
            }
        }
        impl std::ops::AddAssign for $t {
            #[inline]
            fn add_assign(&mut self, o: $t) {
                self.linear = add(&self.linear, &o.linear);
                self.angular = add(&self.angular, &o.angular);
            }
        }
        impl std::ops::Mul<f64> for $t {
            type Output = $t;
            #[inline]
            fn mul(self, s: f64) -> $t {
                $t { linear: scale(&self.linear, s), angular: scale(&self.angular, s) }
            }
        }
        impl std::ops::Neg for $t {
            type Output = $t;
            #[inline]
            fn neg(self) -> $t {
                $t { linear: scale(&self.linear, -1.0), angular: scale(&self.angular, -1.0) }
            }
        }
    };
}
linear_ops!(Motion);
linear_ops!(Force);
