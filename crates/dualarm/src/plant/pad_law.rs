//! The contact law of one point of a finger pad pressed on a face of the
//! object (docs/model.md#the-finger-pad-plant): a compliant, unilateral normal force
//! and Coulomb friction with stiction.
//!
//! **Normal** (Kelvin–Voigt, unilateral): with penetration δ (m, > 0 when the
//! point is inside the face) and its rate δ̇,
//! `f_n = max(0, k_n δ + c_n δ̇)` for δ > 0, else 0. The damper is clamped so
//! the contact never pulls.
//!
//! **Tangential** (a spring–damper "bristle" in series with a Coulomb slider):
//! the bristle's deflection `e` (m, along the face) is a state. With `v_t` the
//! tangential velocity of the pad point relative to the face,
//!
//! ```text
//! f_t = sat(k_t e + c_t v_t, μ f_n)                  friction force on the object, along the face
//! ė   = v_t                          while sticking   (|k_t e + c_t v_t| ≤ μ f_n)
//! ė   = (f_t − k_t e) / c_t          while sliding    (the slider moves so that k_t e + c_t ė = ±μ f_n)
//! ```
//!
//! `sat(x, m) = max(−m, min(m, x))`. Both branches give the same ė on the
//! boundary, so ė is a Lipschitz function of the state and a fixed-step
//! integrator sees no jump. At rest under a load below μ f_n the bristle
//! holds it with no drift (true stiction); above it the anchor slides and the
//! friction force is μ f_n. When the point leaves the face (f_n = 0) the
//! bristle relaxes with time constant c_t / k_t. With `c_t = 0` the law is the
//! perfectly plastic limit: the anchor stands still while the spring force is
//! under the limit and is dragged along (ė = 0 while loading further) at it;
//! it is meant for conservative tests (no damping), scenarios keep c_t > 0.

use serde::{Deserialize, Serialize};

use crate::error::{non_negative, positive, ParamError};

/// The pad law's parameters, per contact point (each pad has two, one at each end).
///
/// The defaults describe a stiff rubber pad 10 cm wide: a thin (about 0.5 mm)
/// hard-rubber skin (Young's modulus about 10 MPa, shear modulus about 3 MPa)
/// on a rigid finger, 5 cm × 2 cm per end, gives about 1e7 N/m normal and
/// 5e6 N/m in shear; damping ratios near 0.5 against the tips' effective
/// masses; μ = 1 (rubber on a dry rigid surface); a 10 N preload per pad.
/// Softer pads (1e5–1e6 N/m) make the paper's controller unstable on this
/// plant (docs/holding.md), and a narrower pad cannot carry the contact
/// moments its torques ask for.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PadLaw {
    /// k_n, normal stiffness of one contact point, N/m (1e7).
    pub stiffness: f64,
    /// c_n, normal damping of one contact point, N s/m (2000).
    pub damping: f64,
    /// μ, Coulomb friction coefficient, static = kinetic, dimensionless (1.0).
    pub friction: f64,
    /// w, half-width of the pad, m: its two contact points sit at ±w from the tip
    /// along the pad, perpendicular to the last link (0.05).
    pub half_width: f64,
    /// k_t, tangential (bristle) stiffness of one contact point, N/m (5e6).
    pub tangential_stiffness: f64,
    /// c_t, tangential (bristle) damping of one contact point, N s/m (1000).
    pub tangential_damping: f64,
    /// Normal force of each pad at t = 0, N (10): the run starts from the rigid-grasp
    /// pose with each pad pressed this far into its face, and the bristles holding
    /// the object's weight as the paper's minimum-norm distribution E⁺ g_z shares it.
    pub preload: f64,
}

impl Default for PadLaw {
    fn default() -> Self {
        Self { stiffness: 1e7, damping: 2000.0, friction: 1.0, half_width: 0.05, tangential_stiffness: 5e6, tangential_damping: 1000.0, preload: 10.0 }
    }
}

/// The friction force of one contact point and the rate of its bristle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tangential {
    /// f_t, friction force on the object along the face's n axis, N.
    pub force: f64,
    /// ė, rate of the bristle's deflection, m/s.
    pub rate: f64,
    /// Whether the point sticks (its force is inside the friction cone).
    pub sticking: bool,
}

impl PadLaw {
    /// Validates the law; `field` is its path for error messages (`plant.friction`).
    pub fn validate(&self, field: &str) -> Result<(), ParamError> {
        positive(&format!("{field}.stiffness"), self.stiffness, "N/m")?;
        non_negative(&format!("{field}.damping"), self.damping, "N s/m")?;
        non_negative(&format!("{field}.friction"), self.friction, "dimensionless")?;
        positive(&format!("{field}.half_width"), self.half_width, "m")?;
        positive(&format!("{field}.tangential_stiffness"), self.tangential_stiffness, "N/m")?;
        non_negative(&format!("{field}.tangential_damping"), self.tangential_damping, "N s/m")?;
        non_negative(&format!("{field}.preload"), self.preload, "N")?;
        Ok(())
    }

    /// `f_n = max(0, k_n δ + c_n δ̇)` for penetration δ > 0 (m) at rate δ̇ (m/s); 0 when apart. N.
    #[inline]
    pub fn normal_force(&self, delta: f64, delta_rate: f64) -> f64 {
        if delta > 0.0 {
            (self.stiffness * delta + self.damping * delta_rate).max(0.0)
        } else {
            0.0
        }
    }

    /// The friction force and bristle rate for deflection `e` (m), relative
    /// tangential velocity `v_t` (m/s) and normal force `f_n` (N) (module docs).
    #[inline]
    pub fn tangential(&self, e: f64, v_t: f64, f_n: f64) -> Tangential {
        let limit = self.friction * f_n;
        let (k, c) = (self.tangential_stiffness, self.tangential_damping);
        let trial = k * e + c * v_t;
        if trial.abs() <= limit {
            return Tangential { force: trial, rate: v_t, sticking: true };
        }
        let force = trial.clamp(-limit, limit);
        let rate = if c > 0.0 {
            (force - k * e) / c
        } else if v_t * e < 0.0 {
            // plastic limit: unloading follows the point, loading drags the anchor
            v_t
        } else {
            0.0
        };
        Tangential { force, rate, sticking: false }
    }

    /// Elastic energy of one contact point: `½ k_n δ² (δ > 0) + ½ k_t e²`, J.
    pub fn energy(&self, delta: f64, e: f64) -> f64 {
        let dn = delta.max(0.0);
        0.5 * self.stiffness * dn * dn + 0.5 * self.tangential_stiffness * e * e
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normal_force_is_unilateral() {
        let p = PadLaw::default();
        assert_eq!(p.normal_force(-1e-4, 0.0), 0.0);
        assert_eq!(p.normal_force(1e-6, -10.0), 0.0, "the damper must not pull");
        assert!((p.normal_force(1e-6, 0.0) - 10.0).abs() < 1e-9);
    }

    #[test]
    fn bristle_rate_is_continuous_across_the_cone() {
        let p = PadLaw::default();
        let f_n = 5.0;
        // the boundary k e + c v = μ f_n, approached from both sides
        let v = 0.01;
        let e_b = (p.friction * f_n - p.tangential_damping * v) / p.tangential_stiffness;
        let inside = p.tangential(e_b - 1e-12, v, f_n);
        let outside = p.tangential(e_b + 1e-12, v, f_n);
        assert!(inside.sticking && !outside.sticking);
        assert!((inside.rate - outside.rate).abs() < 1e-6, "{} vs {}", inside.rate, outside.rate);
        assert!((outside.force - p.friction * f_n).abs() < 1e-9);
        // sliding: the bristle force relaxes toward the limit
        let far = p.tangential(2.0 * e_b + 1e-3, v, f_n);
        assert!(far.rate < 0.0 && (far.force - p.friction * f_n).abs() < 1e-12);
        // no normal force: no friction, and the bristle relaxes
        let free = p.tangential(1e-4, 0.0, 0.0);
        assert_eq!(free.force, 0.0);
        assert!(free.rate < 0.0);
    }
}
