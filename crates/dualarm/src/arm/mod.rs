//! A planar serial arm of `N` revolute joints in a vertical plane.
//!
//! Conventions (docs/model.md#the-arm-model): `q[0]` is absolute from +X, the others
//! relative; the absolute link angles are `phi_k = q_0 + ... + q_k`. Link `k`
//! has length `l_k`, mass `m_k`, centre of mass at `r_k` from its proximal
//! joint along the link and inertia `I_k` about its centre of mass.
//!
//! The model is immutable and validated once ([`Arm::new`]); the kinematics
//! live in [`kinematics`], the dynamics in [`dynamics`].

pub mod dynamics;
pub mod kinematics;
pub mod regressor;

pub use kinematics::LinkTrig;

use nalgebra::{SMatrix, SVector, Vector2};
use serde::{Deserialize, Serialize};

use crate::error::{finite, non_negative, positive, ParamError};

/// The physical parameters of one link (SI units).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Link {
    /// Length `l`, joint to joint, m. Reference: 1.0, 0.8, 0.6.
    pub length: f64,
    /// Mass `m`, kg. Reference: 1.5, 1.2, 1.0.
    pub mass: f64,
    /// Distance `r` of the centre of mass from the proximal joint, m; in [0, l].
    pub com: f64,
    /// Moment of inertia `I` about the centre of mass, kg m². Reference: m l²/12.
    pub inertia: f64,
}

impl Link {
    /// A uniform slender rod: centre of mass at mid-length, `I = m l² / 12`.
    pub fn uniform_rod(length: f64, mass: f64) -> Self {
        Self { length, mass, com: 0.5 * length, inertia: mass * length * length / 12.0 }
    }

    /// Checks the link; `field` is its path for error messages.
    pub fn validate(&self, field: &str) -> Result<(), ParamError> {
        positive(&format!("{field}.length"), self.length, "m")?;
        positive(&format!("{field}.mass"), self.mass, "kg")?;
        positive(&format!("{field}.inertia"), self.inertia, "kg m^2")?;
        non_negative(&format!("{field}.com"), self.com, "m")?;
        if self.com > self.length {
            return Err(ParamError::new(format!("{field}.com"), self.com, format!("a distance on the link, in [0, length = {}] m", self.length)));
        }
        Ok(())
    }

    /// The same link with mass and inertia divided by `factor` (a nominal
    /// model under a relative deviation, docs/model.md#the-reference-scenario).
    pub fn scaled_inertial(&self, factor: f64) -> Self {
        Self { mass: self.mass / factor, inertia: self.inertia / factor, ..*self }
    }
}

/// A validated planar arm of `N` links: base position, links, gravity, and the
/// constant coefficients of its mass matrix, computed once.
#[derive(Debug, Clone, PartialEq)]
pub struct Arm<const N: usize> {
    base: Vector2<f64>,
    links: [Link; N],
    gravity: f64,
    /// `a_ij = sum_{k >= max(i,j)} m_k d_ki d_kj + delta_ij I_i`, with
    /// `d_kj = l_j` for `j < k` and `d_kk = r_k`: the mass matrix in absolute
    /// angles is `a_ij cos(phi_i - phi_j)`.
    a: SMatrix<f64, N, N>,
    /// `sum_{k >= j} m_k d_kj`: the first moment of mass carried by joint j's link axis.
    first_moment: SVector<f64, N>,
}

impl<const N: usize> Arm<N> {
    /// Validates the parameters and precomputes the inertia coefficients.
    ///
    /// * `base`: position of joint 1 in the world frame, m.
    /// * `links`: the links from base to tip.
    /// * `gravity`: g, m/s², acting along −Y (9.8 in the reference scenario).
    pub fn new(base: Vector2<f64>, links: [Link; N], gravity: f64) -> Result<Self, ParamError> {
        if N == 0 {
            return Err(ParamError::new("links", 0, "at least one link"));
        }
        finite("base[0]", base.x, "m")?;
        finite("base[1]", base.y, "m")?;
        finite("gravity", gravity, "m/s^2")?;
        for (k, link) in links.iter().enumerate() {
            link.validate(&format!("links[{k}]"))?;
        }
        let d = |k: usize, j: usize| if j < k { links[j].length } else { links[k].com };
        let mut a = SMatrix::<f64, N, N>::zeros();
        let mut first_moment = SVector::<f64, N>::zeros();
        for i in 0..N {
            for j in 0..N {
                let mut sum = 0.0;
                for (k, link) in links.iter().enumerate().skip(i.max(j)) {
                    sum += link.mass * d(k, i) * d(k, j);
                }
                if i == j {
                    sum += links[i].inertia;
                }
                a[(i, j)] = sum;
            }
            first_moment[i] = links.iter().enumerate().skip(i).map(|(k, l)| l.mass * d(k, i)).sum();
        }
        Ok(Self { base, links, gravity, a, first_moment })
    }

    /// Position of joint 1, m.
    pub fn base(&self) -> Vector2<f64> {
        self.base
    }
    /// The links, base to tip.
    pub fn links(&self) -> &[Link; N] {
        &self.links
    }
    /// Gravitational acceleration g, m/s² (along −Y).
    pub fn gravity(&self) -> f64 {
        self.gravity
    }
    /// Total mass of the arm, kg.
    pub fn total_mass(&self) -> f64 {
        self.links.iter().map(|l| l.mass).sum()
    }
    /// The same arm with every mass and inertia divided by `factor`.
    pub fn scaled_inertial(&self, factor: f64) -> Result<Self, ParamError> {
        Self::new(self.base, self.links.map(|l| l.scaled_inertial(factor)), self.gravity)
    }
}
