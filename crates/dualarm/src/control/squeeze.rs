//! The squeeze (internal force) term added to the paper's force distribution
//! (docs/model.md#the-squeeze-laws): `F^d = E⁺ F_z^d + N f_int`, with N the unit
//! null-space vector of E ([`crate::grasp::Grasp::internal_force`]), so the
//! squeeze leaves the desired resultant F_z^d unchanged.
//!
//! `auto-forces` takes, at every instant, the smallest `f_int ≥ 0` that puts both
//! desired contact forces inside their friction cones with a margin m:
//! `|λ_i^d| ≤ (1 − m) μ f_i^d`, i = 1, 2, from the controller's own F_z^d
//! (its estimate σ̂₀, eq. 16) and the pads' μ — no force sensor. With
//! `F₀ = E⁺ F_z^d` and `N = (a₁, b₁, a₂, b₂)`, contact i's two inequalities
//! are linear in f_int: `(c a_i ∓ b_i) f_int ≥ ±λ₀ᵢ − c f₀ᵢ`, c = (1 − m) μ.
//! Each whose coefficient is positive gives a lower bound; f_int is the
//! largest of them and 0. A coefficient ≤ 0 (N itself outside the reduced
//! cone, possible only for `|Y_1 − Y_2| ≥ c L`) cannot be met by squeezing and
//! is left out.
//!
//! `auto` (the one that holds the reference object): a flat pad of half-width w
//! can carry a moment only up to `w f_i`, and the controller's torques ask for
//! contact moments the paper's E does not see (its network's bias, the
//! object counted twice by the "paper" f0, docs/model.md#the-nominal-part-f0-variants-paper-and-split). `auto` takes
//! the contact wrenches `(f_i, λ_i, μ_i)` that the controller's own
//! rigid-grasp model predicts for its own torque (nominal masses, no sensor)
//! and the smallest f_int ≥ 0 with, for both contacts,
//! `|λ_i| ≤ (1 − m) μ f_i` and `|μ_i| ≤ (1 − m) w f_i` after the squeeze.
//! In that model the squeeze's torque `J_Bᵀ N f_int` adds exactly `N f_int`
//! to the contact forces (it moves nothing: `Aᵀ J_Bᵀ N = E N = 0`).

use nalgebra::Vector4;

use super::grasp_force_optimization::PadCones;
use crate::plant::ContactWrench;
use serde::de::{self, Visitor};
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// What the controller adds along N. Written in a scenario as `"off"`,
/// `"auto-forces"`, `"auto"`, or a number: the constant f_int in N (`squeeze = 20`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Squeeze {
    /// No internal force: the paper's minimum-norm `F^d = E⁺ F_z^d`.
    #[default]
    Off,
    /// A constant f_int, N, along the unit vector N (with Y_1 = Y_2 each pad's
    /// desired normal force rises by f_int/√2).
    Constant(f64),
    /// The smallest f_int ≥ 0 that keeps the contact wrenches the controller's
    /// own rigid-grasp model predicts inside each pad's wrench cone — friction
    /// `|λ_i| ≤ (1 − m) μ f_i` and moment `|μ_i| ≤ (1 − m) w f_i` — with the
    /// margin m = `controller.friction_margin` (module docs).
    Auto,
    /// The internal wrench (three components: squeeze, tangential, moment) of
    /// least squeeze that keeps both pads' predicted wrenches inside their wrench
    /// cones shrunk by the margin, with each normal force at least
    /// `controller.min_normal_force` (and at most `controller.max_normal_force`),
    /// or the least-violating one when none does
    /// ([`super::grasp_force_optimization`]; docs/model.md, *Optimal squeeze*).
    Optimal,
    /// Forces only: the smallest f_int ≥ 0 that keeps the paper's desired
    /// forces `E⁺ F_z^d` (which carry no moments) inside their friction cones
    /// with the margin. Not enough to hold the reference object (docs/holding.md).
    AutoForces,
}

impl Squeeze {
    /// Every named mode, as written in a scenario (a number is a constant
    /// f_int): the one list that parsing, writing and messages use.
    pub const NAMED: [(&'static str, Squeeze); 4] =
        [("off", Squeeze::Off), ("auto", Squeeze::Auto), ("auto-forces", Squeeze::AutoForces), ("optimal", Squeeze::Optimal)];

    /// The named modes, quoted and joined: `"off", "auto", "auto-forces"`.
    pub fn named_list() -> String {
        Self::NAMED.iter().map(|(n, _)| format!("\"{n}\"")).collect::<Vec<_>>().join(", ")
    }
}

impl Serialize for Squeeze {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match (self, Self::NAMED.iter().find(|(_, m)| m == self)) {
            (Squeeze::Constant(f), _) => s.serialize_f64(*f),
            (_, Some((name, _))) => s.serialize_str(name),
            (other, None) => Err(serde::ser::Error::custom(format!("squeeze mode {other:?} has no name in Squeeze::NAMED"))),
        }
    }
}

struct SqueezeVisitor;

impl Visitor<'_> for SqueezeVisitor {
    type Value = Squeeze;
    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(f, "one of {} or an internal force in N (a finite number >= 0)", Squeeze::named_list())
    }
    fn visit_str<E: de::Error>(self, v: &str) -> Result<Squeeze, E> {
        let v = v.trim();
        match Squeeze::NAMED.iter().find(|(n, _)| *n == v) {
            Some((_, mode)) => Ok(*mode),
            None => v.parse::<f64>().map_err(|_| E::invalid_value(de::Unexpected::Str(v), &self)).and_then(|f| self.visit_f64(f)),
        }
    }
    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Squeeze, E> {
        if v.is_finite() && v >= 0.0 {
            Ok(Squeeze::Constant(v))
        } else {
            Err(E::invalid_value(de::Unexpected::Float(v), &self))
        }
    }
    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Squeeze, E> {
        self.visit_f64(v as f64)
    }
    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Squeeze, E> {
        self.visit_f64(v as f64)
    }
}

impl<'de> Deserialize<'de> for Squeeze {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Squeeze, D::Error> {
        d.deserialize_any(SqueezeVisitor)
    }
}

/// The squeeze a controller applies: the mode, and for `auto` the pads' μ and the margin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SqueezeLaw {
    /// Off, constant or auto.
    pub mode: Squeeze,
    /// μ the controller assumes for both pads.
    pub friction: f64,
    /// m in [0, 1): auto keeps `|λ_i^d| ≤ (1 − m) μ f_i^d`.
    pub margin: f64,
    /// w, the pads' half-width the controller assumes, m (`auto` and `optimal`).
    pub half_width: f64,
    /// f_min, the least normal force `optimal` keeps on each pad, N.
    pub min_normal_force: f64,
    /// f_max, the largest normal force `optimal` asks of each pad, N (∞: none).
    pub max_normal_force: f64,
}

impl SqueezeLaw {
    /// The law's cones for a grasp of face-to-face width `width` (L, m) and
    /// offset difference `offset_difference` (Y_1 − Y_2, m), for `optimal`.
    pub fn cones(&self, width: f64, offset_difference: f64) -> PadCones {
        PadCones {
            friction_slope: (1.0 - self.margin) * self.friction,
            moment_slope: (1.0 - self.margin) * self.half_width,
            half_width: self.half_width,
            width,
            offset_difference,
            min_normal_force: self.min_normal_force,
            max_normal_force: self.max_normal_force,
        }
    }

    /// The internal force f_int, N, for the minimum-norm distribution `f0 = E⁺ F_z^d`
    /// and the unit null-space vector `n` of E (module docs). For `Auto`,
    /// `predicted` are the contact wrenches the controller's model predicts
    /// without the squeeze (unused otherwise). 0 for `Optimal`, whose internal
    /// wrench is not along n ([`super::grasp_force_optimization`]).
    pub fn internal_force(&self, f0: &Vector4<f64>, n: &Vector4<f64>, predicted: &[ContactWrench; 2]) -> f64 {
        let c = (1.0 - self.margin) * self.friction;
        match self.mode {
            Squeeze::Off | Squeeze::Optimal => 0.0,
            Squeeze::Constant(f) => f,
            Squeeze::AutoForces => auto_internal_force(f0, n, c),
            Squeeze::Auto => {
                let p = Vector4::new(predicted[0].f, predicted[0].lambda, predicted[1].f, predicted[1].lambda);
                let mut f = auto_internal_force(&p, n, c);
                let capacity = (1.0 - self.margin) * self.half_width;
                for (i, w) in predicted.iter().enumerate() {
                    // |μ_i| ≤ (1 − m) w (f_i + a_i f)
                    if n[2 * i] > 0.0 && capacity > 0.0 {
                        f = f.max((w.n.abs() / capacity - w.f) / n[2 * i]);
                    }
                }
                f
            }
        }
    }
}

/// The smallest f ≥ 0 with `|λ0_i + b_i f| ≤ c (f0_i + a_i f)` for both contacts
/// (`f0 = (f0_1, λ0_1, f0_2, λ0_2)`, `n = (a_1, b_1, a_2, b_2)`), leaving out
/// the inequalities that squeezing cannot meet.
pub fn auto_internal_force(f0: &Vector4<f64>, n: &Vector4<f64>, c: f64) -> f64 {
    let mut f: f64 = 0.0;
    for i in 0..2 {
        let (fi, li, ai, bi) = (f0[2 * i], f0[2 * i + 1], n[2 * i], n[2 * i + 1]);
        for sign in [1.0, -1.0] {
            // sign λ ≤ c f  ⇔  (c a_i − sign b_i) f ≥ sign λ0_i − c f0_i
            let coeff = c * ai - sign * bi;
            if coeff > 0.0 {
                f = f.max((sign * li - c * fi) / coeff);
            }
        }
    }
    f
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_named_mode_reads_back_and_the_message_offers_exactly_those() {
        use serde::de::value::{Error, StrDeserializer};
        for (name, mode) in Squeeze::NAMED {
            assert_eq!(Squeeze::deserialize(StrDeserializer::<Error>::new(name)).unwrap(), mode);
        }
        let e = Squeeze::deserialize(StrDeserializer::<Error>::new("auto-pad")).unwrap_err().to_string();
        assert!(e.contains("\"off\", \"auto\", \"auto-forces\", \"optimal\" or an internal force"), "{e}");
        assert_eq!(Squeeze::deserialize(StrDeserializer::<Error>::new("12.5")).unwrap(), Squeeze::Constant(12.5));
    }

    #[test]
    fn auto_is_the_smallest_force_inside_both_cones() {
        let n = Vector4::new(1.0, 0.1, 1.0, -0.1) / (2.02f64).sqrt();
        let c = 0.8 * 0.7;
        for f0 in [Vector4::new(-3.0, -4.9, 2.0, -4.9), Vector4::new(10.0, 1.0, 12.0, -2.0), Vector4::new(0.0, 6.0, -1.0, 3.0)] {
            let f = auto_internal_force(&f0, &n, c);
            let inside = |f: f64| {
                let g = f0 + n * f;
                (0..2).all(|i| g[2 * i + 1].abs() <= c * g[2 * i] + 1e-9)
            };
            assert!(inside(f), "{f0:?}: f = {f} is not inside");
            if f > 0.0 {
                assert!(!inside(f - 1e-6), "{f0:?}: f = {f} is not the smallest");
            }
        }
    }

    #[test]
    fn parses_off_auto_and_numbers() {
        use serde::de::value::{Error, F64Deserializer, StrDeserializer, U64Deserializer};
        use serde::de::IntoDeserializer;
        let s = |v: &str| Squeeze::deserialize(IntoDeserializer::<Error>::into_deserializer(v) as StrDeserializer<Error>);
        assert_eq!(s("off").unwrap(), Squeeze::Off);
        assert_eq!(s("auto-forces").unwrap(), Squeeze::AutoForces);
        assert_eq!(s("auto").unwrap(), Squeeze::Auto);
        assert_eq!(s("optimal").unwrap(), Squeeze::Optimal);
        assert_eq!(s("12.5").unwrap(), Squeeze::Constant(12.5));
        assert!(s("-1").unwrap_err().to_string().contains("internal force"));
        assert!(s("tight").is_err());
        let f: F64Deserializer<Error> = 20.0.into_deserializer();
        assert_eq!(Squeeze::deserialize(f).unwrap(), Squeeze::Constant(20.0));
        let u: U64Deserializer<Error> = 7u64.into_deserializer();
        assert_eq!(Squeeze::deserialize(u).unwrap(), Squeeze::Constant(7.0));
    }
}
