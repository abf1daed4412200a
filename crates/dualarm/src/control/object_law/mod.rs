//! How the object model σ̂₀ = (M̂, Ĵ) of eq. (19) learns
//! (`controller.object_law`; docs/model.md#the-object-laws-payload-identification).
//!
//! * `paper`: eq. (17), `dσ̂₀/dt = −Γ₀ Y₀ᵀ s₀`, from the tracking error alone
//!   ([`super::object_model`]; the default).
//! * `composite` ([`composite`]): composite adaptation with a least-squares
//!   gain (Slotine & Li 1989), in information form.
//! * `memory` ([`memory`]): composite learning with an information memory
//!   (Pan & Yu 2016, 2018).
//! * `drem` ([`drem`]): dynamic regressor extension and mixing (Aranovskiy,
//!   Bobtsov, Ortega & Pyrkin 2017), on the object's parameters after the
//!   arms' are eliminated.
//!
//! The three learning laws share the filtered regression of [`regression`]
//! (no acceleration, no force sensor: the joint torques through the arms' model
//! and the grasp) and its information integrals `Q = ∫ W_Sᵀ W_S`,
//! `r = ∫ W_Sᵀ y_S` (with forgetting ℓ), over the free parameters S: the
//! object's (M, J) and, with `controller.identification.arms`, the arms'
//! identifiable ones. Their estimate is kept physically consistent by
//! projection ([`consistency`]). Their certificate ([`Identification::excitation`])
//! is the smallest eigenvalue of the object's information after the arms'
//! parameters are eliminated, in relative units.
//!
//! State layout (after Ŵ): the law's estimate (memory: the p free
//! parameters; drem: (M̂, Ĵ); composite: none), then the filter (45), then Q
//! (p×p row-major), then r (composite: b = P₀⁻¹θ₀ + r − ∫ Y₀ᵀ s₀).

pub mod composite;
pub mod consistency;
pub mod dense;
pub mod drem;
pub mod memory;
pub mod regression;

use nalgebra::{SVector, Vector2, Vector6};
use serde::{Deserialize, Serialize};

use self::consistency::{ConsistentSet, Metric};
use self::regression::{Basis, Filter, FULL};
use crate::error::ParamError;
use crate::model::{DualArm, GraspKinematics};

/// `controller.object_law`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ObjectLaw {
    /// Eq. (17): adapts from the tracking error alone (the paper's).
    #[default]
    Paper,
    /// Composite adaptation with a least-squares gain ([`composite`]).
    Composite,
    /// Composite learning with an information memory ([`memory`]).
    Memory,
    /// Dynamic regressor extension and mixing ([`drem`]).
    Drem,
}

impl ObjectLaw {
    /// Every law, as written in a scenario.
    pub const ALL: [&'static str; 4] = ["paper", "composite", "memory", "drem"];

    /// True for the paper's law (today's outputs).
    pub fn is_paper(&self) -> bool {
        *self == ObjectLaw::Paper
    }
}

/// `controller.identification.arms`: what of the arms the law identifies
/// with the object (the rest comes from the nominal model).
/// docs/payload.md#what-the-torques-can-tell-apart says which choices leave
/// (M, J) identifiable.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ArmIdentification {
    /// Nothing: the arms' nominal model is trusted (its error biases M̂, Ĵ).
    Nominal,
    /// One scale per arm, `β_i = κ_i β_nom,i`: the model error of the
    /// paper's deviation ("ΔH_p = 30 % H_0"), every mass and inertia of an arm
    /// off by one factor. (M, J) stay identifiable.
    #[default]
    Scale,
    /// Links 1 and 2 and link 3's mass (a_11, a_22, m_1, m_2 of each arm). With
    /// the contacts on the object's centre line (Y_1 = Y_2 = 0) the wrists and
    /// the centre are collinear and M is not identifiable (certificate 0).
    Proximal,
    /// All six base parameters of each arm: (M, J) are never identifiable
    /// (the grasp welds the object to link 3: certificate 0).
    All,
}

impl ArmIdentification {
    /// Every choice, as written in a scenario.
    pub const ALL: [&'static str; 4] = ["nominal", "scale", "proximal", "all"];

    /// The free parameters and how they make φ = (M, J, β_1, β_2)
    /// (β = a_11, a_22, a_33, m_1, m_2, m_3), about the nominal `phi`.
    pub fn basis(self, phi: &SVector<f64, FULL>) -> Basis {
        match self {
            ArmIdentification::Nominal => Basis::entries(&[0, 1], phi),
            ArmIdentification::Scale => Basis::arm_scales(phi),
            ArmIdentification::Proximal => Basis::entries(&[0, 1, 2, 3, 5, 6, 8, 9, 11, 12], phi),
            ArmIdentification::All => Basis::entries(&[0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13], phi),
        }
    }
}

/// `controller.identification.regressor`: the motion the regressor W is
/// computed along.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum RegressorSource {
    /// The measured motion (z, ż): exact while the sensors are, but a noisy or
    /// lagging velocity enters W itself and biases the least-squares estimate
    /// (errors in the variables).
    #[default]
    Measured,
    /// The planned motion (z_d, ż_d): free of sensor noise, so noise in the
    /// torque side averages out, and of the velocity filter's lag; off by the
    /// tracking error (the planned regressor as its own instrument, after
    /// M. Janot, P.-O. Vandanjon and M. Gautier, "A generic instrumental
    /// variable approach for industrial robot identification", IEEE TCST
    /// 22(1), 2014).
    Planned,
}

impl RegressorSource {
    /// Every choice, as written in a scenario.
    pub const ALL: [&'static str; 2] = ["measured", "planned"];
}

/// `[controller.identification]`: the learning laws' settings, each absent
/// (its default) unless given. Used only by `object_law` other than `paper`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IdentificationSpec {
    /// λ_f, 1/s: the regression filter `λ_f/(s + λ_f)` (default [`DEFAULT_FILTER`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub filter: Option<f64>,
    /// ℓ ≥ 0, 1/s: forgetting of the information integrals (default 0: the whole run).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub forgetting: Option<f64>,
    /// What of the arms is identified too (default "scale").
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub arms: Option<ArmIdentification>,
    /// w₀ > 0, N² s: the prior's weight, `P₀⁻¹ = diag(w₀ / φ_nom,i²)`: the
    /// nominal model counts as w₀ of information per parameter at 100 %
    /// relative error (default [`DEFAULT_PRIOR`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub prior: Option<f64>,
    /// memory: κ, drem: γ (1/s), the rate of the prediction term (defaults
    /// [`DEFAULT_MEMORY_GAIN`], [`DEFAULT_DREM_GAIN`]); composite has none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gain: Option<f64>,
    /// k_t ≥ 0: weight of the tracking term `Y₀ᵀ s₀` (composite, memory; default 1, 0: a pure identifier).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tracking: Option<f64>,
    /// The motion W is computed along: "measured" (the default) or "planned".
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub regressor: Option<RegressorSource>,
    /// Keep (M̂, Ĵ) physically consistent by projection (default true).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub projection: Option<bool>,
}

/// λ_f when `controller.identification.filter` is absent, 1/s.
pub const DEFAULT_FILTER: f64 = 20.0;
/// w₀ when `controller.identification.prior` is absent, N² s.
pub const DEFAULT_PRIOR: f64 = 1e-5;
/// κ of `memory` when `controller.identification.gain` is absent, 1/s.
pub const DEFAULT_MEMORY_GAIN: f64 = 20.0;
/// γ of `drem` when `controller.identification.gain` is absent, 1/s.
pub const DEFAULT_DREM_GAIN: f64 = 50.0;

impl IdentificationSpec {
    /// True when nothing is given.
    pub fn is_empty(&self) -> bool {
        *self == Self::default()
    }

    /// Validates the settings for `law`, the nominal model `nominal` and the
    /// control period `period` (None: continuous time), where the Euler step
    /// bounds the rates: `T λ_f ≤ 1`, `T ℓ < 1`, memory `T κ p < 2`, drem `T γ < 2`.
    pub fn identification(&self, law: ObjectLaw, nominal: &DualArm, period: Option<f64>) -> Result<Option<Identification>, ParamError> {
        const K: &str = "controller.identification";
        if law.is_paper() {
            if !self.is_empty() {
                return Err(ParamError::new(
                    K,
                    "(given)",
                    "controller.object_law = \"composite\", \"memory\" or \"drem\" (the paper's law has no identification settings)",
                ));
            }
            return Ok(None);
        }
        let period_note = |what: &str| match period {
            Some(t) => format!("{what} at controller.rate = {} Hz", 1.0 / t),
            None => what.to_string(),
        };
        // a number in (lo, hi] or [lo, hi) etc.; `why` says where a period-dependent bound comes from
        let ranged = |name: &str, v: f64, lo: (f64, bool), hi: (f64, bool), unit: &str, why: &str| -> Result<f64, ParamError> {
            let above = if lo.1 { v > lo.0 } else { v >= lo.0 };
            let below = if hi.1 { v < hi.0 } else { v <= hi.0 };
            if v.is_finite() && above && below {
                Ok(v)
            } else {
                let (a, b) = (if lo.1 { "(" } else { "[" }, if hi.1 { ")" } else { "]" });
                Err(ParamError::new(format!("{K}.{name}"), v, format!("a number in {a}{}, {}{b} {unit}{why}", lo.0, hi.0)))
            }
        };
        // the tighter of a plausible magnitude and the Euler step's bound `bound / (n T)`
        let euler = |bound: f64, n: f64, plausible: f64| -> (f64, bool) {
            match period {
                Some(t) if bound / (n * t) < plausible => (bound / (n * t), true),
                _ => (plausible, false),
            }
        };
        let filter = ranged(
            "filter",
            self.filter.unwrap_or(DEFAULT_FILTER),
            (0.0, true),
            match period {
                Some(t) if 1.0 / t < 1e4 => (1.0 / t, false),
                _ => (1e4, false),
            },
            "1/s",
            &period_note(" (the filter's Euler step needs T λ_f <= 1)"),
        )?;
        let forgetting = ranged("forgetting", self.forgetting.unwrap_or(0.0), (0.0, false), euler(1.0, 1.0, 1e3), "1/s", &period_note(" (T ℓ < 1)"))?;
        let prior = ranged("prior", self.prior.unwrap_or(DEFAULT_PRIOR), (0.0, true), (1e6, false), "N^2 s", "")?;
        let arms = self.arms.unwrap_or_default();
        let nominal_phi = regression::parameters(nominal);
        let free = arms.basis(&nominal_phi);
        let gain = match law {
            ObjectLaw::Composite => {
                if let Some(g) = self.gain {
                    return Err(ParamError::new(
                        format!("{K}.gain"),
                        g,
                        "no gain for object_law = \"composite\" (its least-squares gain is set by prior); used by memory and drem",
                    ));
                }
                0.0
            }
            ObjectLaw::Memory => ranged(
                "gain",
                self.gain.unwrap_or(DEFAULT_MEMORY_GAIN),
                (0.0, true),
                euler(2.0, 1.0, 1e4),
                "1/s",
                &period_note(" (the memory's Euler step needs T κ < 2)"),
            )?,
            ObjectLaw::Drem => ranged("gain", self.gain.unwrap_or(DEFAULT_DREM_GAIN), (0.0, true), euler(2.0, 1.0, 1e4), "1/s", &period_note(" (T γ < 2)"))?,
            ObjectLaw::Paper => unreachable!("handled above"),
        };
        let tracking = match (law, self.tracking) {
            (ObjectLaw::Drem, Some(k)) => {
                return Err(ParamError::new(
                    format!("{K}.tracking"),
                    k,
                    "no tracking term for object_law = \"drem\" (a pure estimator); used by composite and memory",
                ))
            }
            (_, k) => ranged("tracking", k.unwrap_or(1.0), (0.0, false), (1e6, false), "", "")?,
        };
        let mut prior_diag = [0.0; FULL];
        for (j, t) in free.theta0().iter().enumerate() {
            prior_diag[j] = prior / (t * t).max(f64::MIN_POSITIVE);
        }
        let object = &nominal.object;
        Ok(Some(Identification {
            law,
            filter: Filter { lambda: filter, lag: None },
            forgetting,
            prior: prior_diag,
            gain,
            tracking,
            projection: self.projection.unwrap_or(true),
            regressor: self.regressor.unwrap_or_default(),
            free,
            nominal: nominal_phi,
            set: ConsistentSet::new(Vector2::new(object.mass(), object.inertia()), object.width(), object.height()),
        }))
    }
}

/// A validated learning law (module docs) and its settings.
#[derive(Debug, Clone, PartialEq)]
pub struct Identification {
    law: ObjectLaw,
    filter: Filter,
    forgetting: f64,
    /// The diagonal of P₀⁻¹ over the free parameters: w₀ / θ₀,j².
    prior: [f64; FULL],
    gain: f64,
    tracking: f64,
    projection: bool,
    regressor: RegressorSource,
    free: Basis,
    /// φ of the controller's nominal model.
    nominal: SVector<f64, FULL>,
    set: ConsistentSet,
}

/// Where the parts of a law's state are.
#[derive(Debug, Clone, Copy)]
struct Layout {
    estimate: usize,
    filter: usize,
    q: usize,
    r: usize,
    end: usize,
}

impl Identification {
    /// The law.
    pub fn law(&self) -> ObjectLaw {
        self.law
    }

    /// The motion the regressor is computed along.
    pub fn regressor(&self) -> RegressorSource {
        self.regressor
    }

    /// The same law with the regression's velocity lag matched to a sensor
    /// whose q̇ is a backward difference at period `period` through the
    /// first-order low-pass of gain `alpha` per sample
    /// ([`crate::sensors`]): the lag filter's Euler step then delays by the
    /// sensor's mean delay `(1 − α)/α + 1/2` samples, `1/α_v` (at least one
    /// sample: α_v ≤ 1) ([`regression::Filter`]).
    pub fn with_velocity_lag(mut self, period: f64, alpha: f64) -> Self {
        let alpha_v = (1.0 / (1.0 / alpha - 0.5)).min(1.0);
        self.filter.lag = Some(alpha_v / period);
        self
    }

    /// The same law with composite's initial least-squares gain on (M, J) set
    /// to the paper's Γ₀ (eq. 17), `P₀⁻¹ = diag(1/Γ₀, w₀/θ₀,a²)` ([`composite`]):
    /// the law starts as the paper's; the other laws are left as they are.
    pub fn with_tracking_gain(mut self, gamma0: &Vector2<f64>) -> Self {
        if self.law == ObjectLaw::Composite {
            self.prior[0] = 1.0 / gamma0.x;
            self.prior[1] = 1.0 / gamma0.y;
        }
        self
    }

    /// p, the number of identified parameters.
    pub fn parameters(&self) -> usize {
        self.free.len()
    }

    fn layout(&self) -> Layout {
        let p = self.free.len();
        let estimate = match self.law {
            ObjectLaw::Memory => p,
            ObjectLaw::Drem => 2,
            _ => 0,
        };
        let filter = estimate;
        let q = filter + self.filter.dim();
        let r = q + p * p;
        Layout { estimate, filter, q, r, end: r + p }
    }

    /// Length of the law's state.
    pub fn state_dim(&self) -> usize {
        self.layout().end
    }

    /// The prior weight `P₀⁻¹` of free parameter j.
    fn prior_of(&self, j: usize) -> f64 {
        self.prior[j]
    }

    /// The initial state: the estimate at the nominal model, the filter at
    /// rest, no information (composite: b = P₀⁻¹ θ₀).
    pub fn initial_state(&self, x: &mut [f64]) {
        let l = self.layout();
        x[..l.end].fill(0.0);
        let theta0 = self.free.theta0();
        x[..l.estimate].copy_from_slice(&theta0[..l.estimate]);
        if self.law == ObjectLaw::Composite {
            for (j, t) in theta0.iter().enumerate() {
                x[l.r + j] = self.prior[j] * t;
            }
        }
    }

    /// (M̂, Ĵ) that the controller uses, at the law's state `x`: projected onto
    /// the consistent set unless projection is off.
    pub fn estimate(&self, x: &[f64]) -> Vector2<f64> {
        let l = self.layout();
        let raw = match self.law {
            ObjectLaw::Composite => composite::estimate(self, &x[l.q..l.r], &x[l.r..l.end]),
            _ => Vector2::new(x[0], x[1]),
        };
        if self.projection {
            self.set.project(&raw, &self.metric(x))
        } else {
            raw
        }
    }

    /// The metric the law's projection uses at state `x`: composite, the
    /// information of (M, J) with the prior (the Schur complement of P⁻¹);
    /// memory, its gain's N = diag(P₀⁻¹ + Q); drem, relative errors (its
    /// decoupled law descends in any metric).
    fn metric(&self, x: &[f64]) -> Metric {
        let l = self.layout();
        let p = self.free.len();
        let q = &x[l.q..l.r];
        match self.law {
            ObjectLaw::Composite => {
                let mut info = [0.0; dense::MAX * dense::MAX];
                info[..p * p].copy_from_slice(q);
                for j in 0..p {
                    info[j * p + j] += self.prior[j];
                }
                let (s, _) = regression::object_information(&info, &x[l.r..l.end], p);
                Metric(nalgebra::Matrix2::new(s[0], s[1], s[1], s[2]))
            }
            ObjectLaw::Memory => {
                let mut n = [0.0; dense::MAX * dense::MAX];
                memory::metric(self, q, &mut n);
                let (s, _) = regression::object_information(&n, &x[l.r..l.end], p);
                Metric(nalgebra::Matrix2::new(s[0], s[1], s[1], s[2]))
            }
            _ => Metric::relative(&self.set),
        }
    }

    /// The law's rates at the state `x` into `dx`, for the torque `tau` it
    /// applies at the (measured) kinematic state `kin`, the regressor's state
    /// `along` (`kin`, or the planned motion's: [`RegressorSource`]), and the
    /// tracking term `Y₀ᵀ s₀` (`tracking`, the paper's eq. 17 without its
    /// gain). `model` is the controller's nominal model (geometry, gravity);
    /// `gamma0` = Γ₀ (memory's tracking gain).
    pub fn rates(
        &self,
        model: &DualArm,
        kin: &GraspKinematics,
        along: &GraspKinematics,
        tau: &Vector6<f64>,
        tracking: &Vector2<f64>,
        gamma0: &Vector2<f64>,
        x: &[f64],
        dx: &mut [f64],
    ) {
        let l = self.layout();
        let p = self.free.len();
        let (yp, yr) = regression::momentum_and_rest(model, along);
        let torque = regression::object_torque(kin, tau);
        let filter = &x[l.filter..l.q];
        self.filter.rates(&yp, &yr, &torque, filter, &mut dx[l.filter..l.q]);
        let (w, y) = self.filter.filtered(&yp, filter);
        let mut w_s = [0.0; 3 * FULL];
        let y_s = regression::select(&w, &y, &self.free, &mut w_s);
        let (q, r) = (&x[l.q..l.r], &x[l.r..l.end]);
        {
            let (dq, dr) = dx[l.q..l.end].split_at_mut(p * p);
            regression::information_rates(&w_s, &y_s, p, self.forgetting, q, r, dq, dr);
        }
        let track = tracking * self.tracking;
        match self.law {
            ObjectLaw::Composite => composite::add_rates(self, &track, &mut dx[l.r..l.end]),
            ObjectLaw::Memory => memory::estimate_rate(self, &x[..p], q, r, &track.component_mul(gamma0), self.projection, &mut dx[..p]),
            ObjectLaw::Drem => drem::estimate_rate(self, &x[..2], q, r, &mut dx[..2]),
            ObjectLaw::Paper => unreachable!("the paper's law has no identification"),
        }
        if self.projection && self.law == ObjectLaw::Drem {
            let s = Vector2::new(x[0], x[1]);
            let v = self.set.project_rate(&s, &Vector2::new(dx[0], dx[1]), &self.metric(x));
            dx[0] = v.x;
            dx[1] = v.y;
        }
    }

    /// After a discrete (Euler) step: the estimate state back onto the consistent set.
    pub fn project_state(&self, x: &mut [f64]) {
        if self.projection && self.layout().estimate > 0 {
            let s = self.set.project(&Vector2::new(x[0], x[1]), &self.metric(x));
            x[0] = s.x;
            x[1] = s.y;
        }
    }

    /// The excitation certificate: the smallest eigenvalue of the object's
    /// information `S = Q_oo − Q_oa Q_aa⁺ Q_ao` (the arms' identified
    /// parameters eliminated; no prior) in relative units, `D S D` with
    /// D = diag(M₀, J₀), N² s (N m for the moment row). 0: (M, J) cannot be
    /// told apart from the data so far.
    pub fn excitation(&self, x: &[f64]) -> f64 {
        let l = self.layout();
        let (s, _) = regression::object_information(&x[l.q..l.r], &x[l.r..l.end], self.free.len());
        let (m0, j0) = (self.nominal[0], self.nominal[1]);
        dense::min_eigenvalue_2x2(s[0] * m0 * m0, s[1] * m0 * j0, s[2] * j0 * j0).max(0.0)
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// The reference scenario's nominal model with `law`, `arms` and forgetting ℓ.
    pub(crate) fn identification(law: ObjectLaw, arms: ArmIdentification, forgetting: f64) -> Identification {
        let ex = crate::Scenario::default().build().unwrap();
        IdentificationSpec { arms: Some(arms), forgetting: Some(forgetting), ..Default::default() }.identification(law, &ex.nominal, None).unwrap().unwrap()
    }

    #[test]
    fn the_state_starts_at_the_nominal_model_without_information() {
        for law in [ObjectLaw::Composite, ObjectLaw::Memory, ObjectLaw::Drem] {
            let id = identification(law, ArmIdentification::Scale, 0.0);
            let mut x = vec![f64::NAN; id.state_dim()];
            id.initial_state(&mut x);
            let s = id.estimate(&x);
            assert!((s.x - id.nominal[0]).abs() < 1e-12 && (s.y - id.nominal[1]).abs() < 1e-12, "{law:?}: {s}");
            assert_eq!(id.excitation(&x), 0.0, "{law:?}");
        }
    }

    #[test]
    fn gains_outside_their_ranges_are_refused_with_the_range() {
        let ex = crate::Scenario::default().build().unwrap();
        let e = IdentificationSpec { gain: Some(2500.0), ..Default::default() }.identification(ObjectLaw::Memory, &ex.nominal, Some(1e-3)).unwrap_err();
        assert_eq!(e.field, "controller.identification.gain");
        // T κ < 2 at 1 kHz: κ < 2000
        assert!(e.expected.contains("(0, 2000)") && e.expected.contains("1000 Hz"), "{e}");
        let e = IdentificationSpec { filter: Some(-1.0), ..Default::default() }.identification(ObjectLaw::Drem, &ex.nominal, None).unwrap_err();
        assert_eq!(e.field, "controller.identification.filter");
        let e = IdentificationSpec { gain: Some(1.0), ..Default::default() }.identification(ObjectLaw::Composite, &ex.nominal, None).unwrap_err();
        assert!(e.expected.contains("memory and drem"), "{e}");
        let e = IdentificationSpec { tracking: Some(1.0), ..Default::default() }.identification(ObjectLaw::Drem, &ex.nominal, None).unwrap_err();
        assert_eq!(e.field, "controller.identification.tracking");
        let e = IdentificationSpec { prior: Some(0.0), ..Default::default() }.identification(ObjectLaw::Composite, &ex.nominal, None).unwrap_err();
        assert_eq!(e.field, "controller.identification.prior");
        let e = IdentificationSpec { prior: Some(1.0), ..Default::default() }.identification(ObjectLaw::Paper, &ex.nominal, None).unwrap_err();
        assert_eq!(e.field, "controller.identification");
    }
}
