//! What a run leaves behind: one [`Sample`] per step and one at the end (the
//! rows of `timeseries.csv`), a [`Recorder`] observer that keeps them in
//! memory (for tests and short runs; `dualarm_io::run_folder::RunWriter`
//! streams them to disk instead), and the run's [`Summary`], computed sample
//! by sample (a `Summary` is itself an observer). Each column of a sample is
//! written once, in one table: name, unit, meaning and how it is filled.

use crate::closed_loop::{ClosedLoop, StepOutputs};
use crate::sim::Observer;

/// One column of `timeseries.csv`: its header name, SI unit and meaning.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Column {
    /// Header name.
    pub name: &'static str,
    /// SI unit ("—" when dimensionless).
    pub unit: &'static str,
    /// What it holds.
    pub meaning: &'static str,
}

/// The columns of a sample (`COLUMNS`, in order) and how each is filled
/// from one evaluation's outputs (`Sample::from_outputs`), in one table: a
/// column's name, unit, meaning and value are written once, side by side.
macro_rules! timeseries_columns {
    (
        fn from_outputs($o:ident: &StepOutputs, $w_hat_norm:ident: f64) { $($prelude:tt)* }
        $( $name:literal, $unit:literal, $meaning:literal => $fill:expr; )*
    ) => {
        /// The columns of a sample, in order: `timeseries.csv`'s header.
        pub const COLUMNS: [Column; [$($name),*].len()] = [$(Column { name: $name, unit: $unit, meaning: $meaning }),*];

        impl Sample {
            /// The sample of one evaluation's outputs; `w_hat_norm` is ‖Ŵ‖ at
            /// the same state ([`crate::control::Controller::weight_norm`]).
            pub fn from_outputs($o: &StepOutputs, $w_hat_norm: f64) -> Self {
                $($prelude)*
                Sample([$($fill),*])
            }
        }
    };
}

timeseries_columns! {
    fn from_outputs(o: &StepOutputs, w_hat_norm: f64) {
        let k = &o.kin;
        let r = &o.reference;
        let c = &o.control;
        let p = &o.plant;
        let w = &p.wrench;
        let q = k.q();
        let e = r.z - k.z;
        let sigma_min = k.sigma_min();
        // |λ|/f: the friction coefficient the contact needs (∞ when it pulls or is free)
        let traction = |i: usize| if w[i].f > 0.0 { w[i].lambda.abs() / w[i].f } else { f64::INFINITY };
        // the pad's wrench cone: max(|λ|/(μ f), |n|/(w f)) ≤ 1 inside (NaN on the rigid grasp)
        let cone = |i: usize| (traction(i) / p.friction_coefficient[i]).max(if w[i].f > 0.0 { w[i].n.abs() / (p.pad_half_width * w[i].f) } else { f64::INFINITY });
        let cone = |i: usize| if p.pad_half_width.is_nan() { f64::NAN } else { cone(i) };
        // the internal (squeeze) force Nᵀ F, asked (F^d) and delivered (the contact forces)
        let n = &c.internal_direction;
        let delivered = n[0] * w[0].f + n[1] * w[0].lambda + n[2] * w[1].f + n[3] * w[1].lambda;
    }
    "t", "s", "time" => o.t;
    "x", "m", "object pose z: x" => k.z.x;
    "y", "m", "object pose z: y" => k.z.y;
    "theta", "rad", "object pose z: θ" => k.z.z;
    "x_d", "m", "planned pose z_d: x" => r.z.x;
    "y_d", "m", "planned pose z_d: y" => r.z.y;
    "theta_d", "rad", "planned pose z_d: θ" => r.z.z;
    "f1", "N", "normal force f_1 of contact 1 on the object (> 0 presses)" => w[0].f;
    "lambda1", "N", "tangential force λ_1 of contact 1 (along −n)" => w[0].lambda;
    "mu1", "N m", "contact moment n_1 of contact 1 (the column keeps its first name; μ is the friction coefficient)" => w[0].n;
    "f2", "N", "normal force f_2 of contact 2 on the object (> 0 presses)" => w[1].f;
    "lambda2", "N", "tangential force λ_2 of contact 2 (along −n)" => w[1].lambda;
    "mu2", "N m", "contact moment n_2 of contact 2" => w[1].n;
    "tau1", "N m", "joint torque τ_1 (arm 1, joint 1)" => c.tau[0];
    "tau2", "N m", "joint torque τ_2 (arm 1, joint 2)" => c.tau[1];
    "tau3", "N m", "joint torque τ_3 (arm 1, joint 3)" => c.tau[2];
    "tau4", "N m", "joint torque τ_4 (arm 2, joint 1)" => c.tau[3];
    "tau5", "N m", "joint torque τ_5 (arm 2, joint 2)" => c.tau[4];
    "tau6", "N m", "joint torque τ_6 (arm 2, joint 3)" => c.tau[5];
    "q1", "rad", "joint angle q_1 (arm 1, absolute from +X)" => q[0].x;
    "q2", "rad", "joint angle q_2 (arm 1, relative)" => q[0].y;
    "q3", "rad", "joint angle q_3 (arm 1, relative)" => q[0].z;
    "q4", "rad", "joint angle q_4 (arm 2, absolute from +X)" => q[1].x;
    "q5", "rad", "joint angle q_5 (arm 2, relative)" => q[1].y;
    "q6", "rad", "joint angle q_6 (arm 2, relative)" => q[1].z;
    "xdot", "m/s", "object velocity ż: x" => k.z_dot.x;
    "ydot", "m/s", "object velocity ż: y" => k.z_dot.y;
    "thetadot", "rad/s", "object velocity ż: θ" => k.z_dot.z;
    "xdot_d", "m/s", "planned velocity ż_d: x" => r.z_dot.x;
    "ydot_d", "m/s", "planned velocity ż_d: y" => r.z_dot.y;
    "thetadot_d", "rad/s", "planned velocity ż_d: θ" => r.z_dot.z;
    "qdot1", "rad/s", "joint rate q̇_1" => k.q_dot[0].x;
    "qdot2", "rad/s", "joint rate q̇_2" => k.q_dot[0].y;
    "qdot3", "rad/s", "joint rate q̇_3" => k.q_dot[0].z;
    "qdot4", "rad/s", "joint rate q̇_4" => k.q_dot[1].x;
    "qdot5", "rad/s", "joint rate q̇_5" => k.q_dot[1].y;
    "qdot6", "rad/s", "joint rate q̇_6" => k.q_dot[1].z;
    "fz_x", "N", "resultant of the contacts on the object F_z: x" => p.resultant.x;
    "fz_y", "N", "resultant of the contacts on the object F_z: y" => p.resultant.y;
    "fz_m", "N m", "resultant of the contacts on the object F_z: moment" => p.resultant.z;
    "fzd_x", "N", "the controller's desired resultant F_z^d (eq. 16): x" => c.fz_d.x;
    "fzd_y", "N", "the controller's desired resultant F_z^d (eq. 16): y" => c.fz_d.y;
    "fzd_m", "N m", "the controller's desired resultant F_z^d (eq. 16): moment" => c.fz_d.z;
    "f1_d", "N", "desired contact force F^d (eq. 18): f_1" => c.f_d[0];
    "lambda1_d", "N", "desired contact force F^d (eq. 18): λ_1" => c.f_d[1];
    "f2_d", "N", "desired contact force F^d (eq. 18): f_2" => c.f_d[2];
    "lambda2_d", "N", "desired contact force F^d (eq. 18): λ_2" => c.f_d[3];
    "w_hat_norm", "—", "Frobenius norm of the network weights Ŵ (NaN when the controller does not say)" => w_hat_norm;
    "m_hat", "kg", "the controller's object estimate M̂" => c.sigma0_hat.x;
    "j_hat", "kg m²", "the controller's object estimate Ĵ" => c.sigma0_hat.y;
    "sigma_min1", "m", "smallest singular value of arm 1's tip Jacobian J_1" => sigma_min[0];
    "sigma_min2", "m", "smallest singular value of arm 2's tip Jacobian J_2" => sigma_min[1];
    "e_x", "m", "tracking error z_d − z: x" => e.x;
    "e_y", "m", "tracking error z_d − z: y" => e.y;
    "e_theta", "rad", "tracking error z_d − z: θ" => e.z;
    "traction1", "—", "|λ_1| / f_1, the friction coefficient contact 1 needs (inf when it pulls)" => traction(0);
    "traction2", "—", "|λ_2| / f_2, the friction coefficient contact 2 needs (inf when it pulls)" => traction(1);
    "friction_ratio1", "—", "traction1 / μ: above 1 contact 1 would slip (NaN on the rigid grasp)" => traction(0) / p.friction_coefficient[0];
    "friction_ratio2", "—", "traction2 / μ: above 1 contact 2 would slip (NaN on the rigid grasp)" => traction(1) / p.friction_coefficient[1];
    "slip1", "m", "slip of contact 1 along its face since the start (0 on the rigid grasp)" => p.slip[0];
    "slip2", "m", "slip of contact 2 along its face since the start (0 on the rigid grasp)" => p.slip[1];
    "gap1", "m", "separation of pad 1 from its face (0 on the rigid grasp)" => p.gap[0];
    "gap2", "m", "separation of pad 2 from its face (0 on the rigid grasp)" => p.gap[1];
    "held", "—", "1 while the object is held, 0 once dropped" => if p.held { 1.0 } else { 0.0 };
    "cone_ratio1", "—", "pad 1's wrench-cone ratio max(|λ_1|/(μ f_1), |n_1|/(w f_1)): inside the cone ≤ 1 (NaN on the rigid grasp)" => cone(0);
    "cone_ratio2", "—", "pad 2's wrench-cone ratio (as cone_ratio1)" => cone(1);
    "internal_force_d", "N", "the internal (squeeze) force asked for, Nᵀ F^d" => n.dot(&c.f_d);
    "internal_force", "N", "the internal force delivered, Nᵀ F (the contact forces)" => delivered;
    "internal_force_predicted", "N", "the internal force the controller's rigid-grasp model predicts (auto and optimal squeeze; NaN otherwise)" => c.internal_force_predicted;
    "squeeze_violation", "N", "the optimal squeeze's least violation of the pads' cones (0 when feasible)" => c.squeeze_violation;
    "excitation", "N² s", "the object law's excitation certificate: smallest eigenvalue of the information about (M, J), arms' parameters eliminated, relative units (0: not identifiable yet; NaN for the paper's law)" => c.excitation;
}

/// One row: the values at the start of a step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample(pub [f64; COLUMNS.len()]);

impl Sample {
    /// The value of column `name` (panics on an unknown name: a programming error).
    pub fn get(&self, name: &str) -> f64 {
        self.0[column(name).expect("known column")]
    }
}

/// Index of a column by name.
pub fn column(name: &str) -> Option<usize> {
    COLUMNS.iter().position(|c| c.name == name)
}

/// The markdown table of the columns (name, unit, meaning), as docs/outputs.md holds it.
pub fn columns_markdown() -> String {
    let mut out = String::from("| column | unit | meaning |\n|---|---|---|\n");
    for c in &COLUMNS {
        out.push_str(&format!("| `{}` | {} | {} |\n", c.name, c.unit, c.meaning.replace('|', "\\|")));
    }
    out
}

/// The column names, in order (the header of `timeseries.csv`).
pub fn column_names() -> impl Iterator<Item = &'static str> {
    COLUMNS.iter().map(|c| c.name)
}

/// An observer that keeps every sample in memory (preallocate with
/// [`Recorder::with_capacity`] to keep the loop free of allocation).
#[derive(Debug, Clone, Default)]
pub struct Recorder {
    /// The samples so far, one per step (and one at the end of a run that reached it).
    pub samples: Vec<Sample>,
}

impl Recorder {
    /// A recorder with room for `steps` samples.
    pub fn with_capacity(steps: usize) -> Self {
        Self { samples: Vec::with_capacity(steps) }
    }
}

impl<P, C> Observer<ClosedLoop<P, C>> for Recorder
where
    ClosedLoop<P, C>: crate::sim::System,
    P: crate::plant::Plant,
    C: crate::control::Controller,
{
    fn observe(&mut self, _t: f64, x: &[f64], system: &ClosedLoop<P, C>) {
        if let Some(o) = system.outputs() {
            let w_hat_norm = system.controller.weight_norm(&x[system.plant_dim()..]);
            self.samples.push(Sample::from_outputs(o, w_hat_norm));
        }
    }
}

/// A [`Summary`] is itself an observer: it takes each step's sample into its
/// figures and keeps nothing else (call [`Summary::finish`] after the run).
impl<P, C> Observer<ClosedLoop<P, C>> for Summary
where
    ClosedLoop<P, C>: crate::sim::System,
    P: crate::plant::Plant,
    C: crate::control::Controller,
{
    fn observe(&mut self, _t: f64, x: &[f64], system: &ClosedLoop<P, C>) {
        if let Some(o) = system.outputs() {
            let w_hat_norm = system.controller.weight_norm(&x[system.plant_dim()..]);
            self.add(&Sample::from_outputs(o, w_hat_norm));
        }
    }
}

/// The figures a run is judged by.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Summary {
    /// max |z_d − z| per axis (x m, y m, θ rad) over the samples while the
    /// object is held (every sample on the rigid grasp): after a drop the
    /// error is the object's free fall, not tracking. NaN without a held sample.
    pub max_abs_error: [f64; 3],
    /// |z_d − z| at the last sample (t = sim.duration for a run that reached its end).
    pub final_abs_error: [f64; 3],
    /// min f_i over the samples while the object is held, N (negative: the
    /// contact pulls; after a drop the pads carry nothing). NaN without a held sample.
    pub min_normal_force: [f64; 2],
    /// max_t max_k |τ_k|, N m.
    pub max_abs_torque: f64,
    /// Number of samples summarised (a run that reaches its end has one more
    /// sample than steps: t = 0, dt, ..., duration).
    pub steps: usize,
    /// max_t |λ_i| / (μ f_i): > 1 means contact i needs more friction than it has
    /// (NaN on the rigid grasp, which has no friction law).
    pub max_friction_ratio: [f64; 2],
    /// max_t |slip_i| along the face, m (0 on the rigid grasp).
    pub max_slip: [f64; 2],
    /// max_t gap_i, the pad's separation from its face, m (0 on the rigid grasp).
    pub max_gap: [f64; 2],
    /// Time of the first sample at which the object was no longer held, s.
    pub dropped_at: Option<f64>,
    /// The drives' torque limits the saturation is counted against
    /// ([`Summary::with_torque_limit`]; None: no limit, no count).
    pub torque_limit: Option<[f64; 6]>,
    /// Per joint, the samples whose applied torque sits at its limit
    /// (`|τ_j| ≥ L_j`: a clamped torque equals its limit exactly).
    pub saturated_samples: [usize; 6],
    /// max over the held samples of `max(|λ_i|/(μ f_i), |μ_i|/(w f_i))`: > 1
    /// means pad i's wrench is outside its wrench cone (NaN on the rigid grasp).
    pub max_cone_ratio: [f64; 2],
    /// Held samples at which the `optimal` squeeze found no internal wrench inside the cones.
    pub squeeze_infeasible_steps: usize,
    /// max over the held samples of the `optimal` squeeze's least violation v*, N (0 when always feasible).
    pub max_squeeze_violation: f64,
    /// max over the held samples of the internal force asked, `Nᵀ F^d`, N (0 without F^d).
    pub max_internal_force_d: f64,
    /// RMS over the held samples of the internal force delivered minus asked,
    /// `Nᵀ (F − F^d)`, N (NaN for a controller without F^d).
    pub internal_force_error_rms: f64,
    /// max over the held samples of `|Nᵀ (F − F^d)|`, N (NaN without F^d).
    pub internal_force_error_max: f64,
    /// The object law's excitation certificate at the last sample (column
    /// `excitation`), N² s; NaN for the paper's law.
    pub final_excitation: f64,
    /// RMS over the held samples of `Nᵀ (F − F̂)`, delivered minus the controller
    /// model's prediction F̂, N (`auto` and `optimal`; NaN for the other laws).
    pub internal_force_prediction_error_rms: f64,
    /// max over the held samples of `|Nᵀ (F − F̂)|`, N (NaN without a prediction).
    pub internal_force_prediction_error_max: f64,
    /// Running sums for the two RMS figures: (Σ err², count), asked then predicted.
    error_sums: [(f64, usize); 2],
    /// Samples taken while the object was held.
    held_samples: usize,
}

impl Summary {
    /// How the run ended, in one word (a run of no sample has not run: `"failed"`): `"dropped"` when the object left the
    /// pads (whether or not the simulation went on to the end: after a drop
    /// the controller lets go and the limp arms may still end the run), else
    /// `"failed"` when the run stopped on a numerical error, else `"ok"`.
    pub fn status(&self, stopped_early: bool) -> &'static str {
        if self.dropped_at.is_some() {
            "dropped"
        } else if stopped_early || self.steps == 0 {
            "failed"
        } else {
            "ok"
        }
    }

    /// Summarises the samples of a run ([`Summary::start`], [`Summary::add`]
    /// for each, [`Summary::finish`]).
    pub fn of(samples: &[Sample]) -> Self {
        let mut s = Summary::start();
        for row in samples {
            s.add(row);
        }
        s.finish()
    }

    /// An empty summary to [`add`](Summary::add) samples to, one at a time as
    /// a run goes (no sample is stored: memory does not grow with the run).
    pub fn start() -> Self {
        Summary {
            min_normal_force: [f64::INFINITY; 2],
            max_abs_torque: 0.0,
            max_friction_ratio: [f64::NEG_INFINITY; 2],
            max_cone_ratio: [f64::NEG_INFINITY; 2],
            internal_force_error_max: f64::NAN,
            internal_force_prediction_error_max: f64::NAN,
            final_excitation: f64::NAN,
            ..Default::default()
        }
    }

    /// The same summary, counting the samples at which each drive sits at `limit`.
    pub fn with_torque_limit(mut self, limit: Option<[f64; 6]>) -> Self {
        self.torque_limit = limit;
        self
    }

    /// Per joint, the fraction of the samples at its torque limit (None
    /// without a limit). With a control rate a sample is a control period, so
    /// this is the fraction of time.
    pub fn saturation_fraction(&self) -> Option<[f64; 6]> {
        let n = self.steps.max(1) as f64;
        self.torque_limit.map(|_| self.saturated_samples.map(|c| c as f64 / n))
    }

    /// Takes one more sample into the figures (the latest one is the final one).
    pub fn add(&mut self, row: &Sample) {
        let c = SUMMARY_COLUMNS;
        if let Some(limit) = &self.torque_limit {
            for j in 0..6 {
                if row.0[c.tau + j].abs() >= limit[j] {
                    self.saturated_samples[j] += 1;
                }
            }
        }
        let held = row.0[c.held] != 0.0;
        for k in 0..3 {
            let e = row.0[c.e + k].abs();
            if held {
                self.max_abs_error[k] = self.max_abs_error[k].max(e);
            }
            self.final_abs_error[k] = e;
        }
        if held {
            self.held_samples += 1;
            self.min_normal_force[0] = self.min_normal_force[0].min(row.0[c.f1]);
            self.min_normal_force[1] = self.min_normal_force[1].min(row.0[c.f2]);
        }
        for k in 0..6 {
            self.max_abs_torque = self.max_abs_torque.max(row.0[c.tau + k].abs());
        }
        for i in 0..2 {
            // NaN (no friction law) stays NaN: f64::max ignores it, so track it apart
            let r = row.0[c.ratio + i];
            self.max_friction_ratio[i] = if r.is_nan() { f64::NAN } else { self.max_friction_ratio[i].max(r) };
            self.max_slip[i] = self.max_slip[i].max(row.0[c.slip + i].abs());
            self.max_gap[i] = self.max_gap[i].max(row.0[c.gap + i]);
        }
        if self.dropped_at.is_none() && row.0[c.held] == 0.0 {
            self.dropped_at = Some(row.0[c.t]);
        }
        self.final_excitation = row.0[c.excitation];
        self.steps += 1;
        if row.0[c.held] != 0.0 {
            self.add_squeeze(row);
        }
    }

    /// The squeeze's figures, from a held sample (after a drop the controller
    /// has let go: its F^d no longer acts on anything).
    fn add_squeeze(&mut self, row: &Sample) {
        let c = SUMMARY_COLUMNS;
        let v = row.0[c.violation];
        if v > 0.0 {
            self.squeeze_infeasible_steps += 1;
        }
        self.max_squeeze_violation = self.max_squeeze_violation.max(v);
        let asked = row.0[c.asked];
        self.max_internal_force_d = self.max_internal_force_d.max(asked);
        for i in 0..2 {
            let r = row.0[c.cone + i];
            self.max_cone_ratio[i] = if r.is_nan() { f64::NAN } else { self.max_cone_ratio[i].max(r) };
        }
        if asked == 0.0 {
            // no F^d: nothing was asked
            return;
        }
        let delivered = row.0[c.delivered];
        let predicted = row.0[c.predicted];
        let max = |m: f64, e: f64| if m.is_nan() { e.abs() } else { m.max(e.abs()) };
        let err = delivered - asked;
        self.error_sums[0].0 += err * err;
        self.error_sums[0].1 += 1;
        self.internal_force_error_max = max(self.internal_force_error_max, err);
        if predicted.is_finite() {
            let err = delivered - predicted;
            self.error_sums[1].0 += err * err;
            self.error_sums[1].1 += 1;
            self.internal_force_prediction_error_max = max(self.internal_force_prediction_error_max, err);
        }
    }

    /// The figures after the last [`add`](Summary::add): a friction ratio no
    /// sample had becomes NaN.
    pub fn finish(mut self) -> Self {
        if self.steps == 0 {
            // no sample: no figure (NaN, `null` in summary.json), never a 0 that reads as a perfect run
            let nan = f64::NAN;
            self.max_abs_error = [nan; 3];
            self.final_abs_error = [nan; 3];
            self.min_normal_force = [nan; 2];
            self.max_abs_torque = nan;
            self.max_slip = [nan; 2];
            self.max_gap = [nan; 2];
            self.max_internal_force_d = nan;
            self.max_squeeze_violation = nan;
        }
        if self.held_samples == 0 {
            // dropped from the first sample: nothing was tracked or pressed while held
            self.max_abs_error = [f64::NAN; 3];
            self.min_normal_force = [f64::NAN; 2];
        }
        self.max_friction_ratio = self.max_friction_ratio.map(|r| if r == f64::NEG_INFINITY { f64::NAN } else { r });
        self.max_cone_ratio = self.max_cone_ratio.map(|r| if r == f64::NEG_INFINITY { f64::NAN } else { r });
        let rms = |(sq, n): (f64, usize)| if n > 0 { (sq / n as f64).sqrt() } else { f64::NAN };
        self.internal_force_error_rms = rms(self.error_sums[0]);
        self.internal_force_prediction_error_rms = rms(self.error_sums[1]);
        self
    }
}

/// Where the columns a [`Summary`] reads are.
struct SummaryColumns {
    t: usize,
    e: usize,
    f1: usize,
    f2: usize,
    tau: usize,
    ratio: usize,
    slip: usize,
    gap: usize,
    held: usize,
    cone: usize,
    asked: usize,
    delivered: usize,
    predicted: usize,
    violation: usize,
    excitation: usize,
}

impl SummaryColumns {
    const fn find(name: &str) -> usize {
        let mut i = 0;
        while i < COLUMNS.len() {
            if const_eq(COLUMNS[i].name, name) {
                return i;
            }
            i += 1;
        }
        panic!("a column the summary reads is missing from COLUMNS")
    }
}

const fn const_eq(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}

static SUMMARY_COLUMNS: &SummaryColumns = &SummaryColumns {
    t: SummaryColumns::find("t"),
    e: SummaryColumns::find("e_x"),
    f1: SummaryColumns::find("f1"),
    f2: SummaryColumns::find("f2"),
    tau: SummaryColumns::find("tau1"),
    ratio: SummaryColumns::find("friction_ratio1"),
    slip: SummaryColumns::find("slip1"),
    gap: SummaryColumns::find("gap1"),
    held: SummaryColumns::find("held"),
    cone: SummaryColumns::find("cone_ratio1"),
    asked: SummaryColumns::find("internal_force_d"),
    delivered: SummaryColumns::find("internal_force"),
    predicted: SummaryColumns::find("internal_force_predicted"),
    violation: SummaryColumns::find("squeeze_violation"),
    excitation: SummaryColumns::find("excitation"),
};
