//! From a validated [`Scenario`] to a runnable closed loop, and running it.

use nalgebra::{Vector2, Vector3, Vector6};

use crate::actuators::Actuators;
use crate::arm::{Arm, Link};
use crate::closed_loop::ClosedLoop;
use crate::control::adaptive::{AdaptiveController, NetworkPart};
use crate::control::computed_torque::ComputedTorque;
use crate::control::discrete::DiscreteController;
use crate::control::rbf::RbfNetwork;
use crate::control::squeeze::{Squeeze, SqueezeLaw};
use crate::control::update_law::UpdateLaw;
use crate::control::{ControlOutputs, Controller, Gains, Passive};
use crate::error::{finite, positive, ParamError, SimError};
use crate::model::{DualArm, GraspKinematics};
use crate::object::Object;
use crate::plant::friction::FrictionPlant;
use crate::plant::rigid::RigidGrasp;
use crate::plant::{Plant, PlantOutputs};
use crate::record::{Sample, Summary};
use crate::sampled_loop::SampledLoop;
use crate::scenario::{ArmSpec, ControllerKind, NominalArm, PlantKind, Scenario};
use crate::sensors::Sensors;
use crate::sim::sampled::PlantStepper;
use crate::sim::step::{choose_step, Step};
use crate::sim::{simulate_with, step_count, Integrator, Observer, Stage, System};
use crate::trajectory::{Quintic, Reference};

/// Any plant a scenario can name (enum dispatch keeps the loop monomorphic).
#[derive(Debug, Clone)]
pub enum AnyPlant {
    /// The rigid grasp.
    Rigid(RigidGrasp),
    /// Finger pads with friction.
    Friction(FrictionPlant),
}

impl Plant for AnyPlant {
    fn state_dim(&self) -> usize {
        match self {
            AnyPlant::Rigid(p) => p.state_dim(),
            AnyPlant::Friction(p) => p.state_dim(),
        }
    }
    fn initial_state(&self, z0: &Vector3<f64>, x: &mut [f64]) -> Result<(), SimError> {
        match self {
            AnyPlant::Rigid(p) => p.initial_state(z0, x),
            AnyPlant::Friction(p) => p.initial_state(z0, x),
        }
    }
    fn measure(&self, t: f64, x: &[f64]) -> Result<GraspKinematics, SimError> {
        match self {
            AnyPlant::Rigid(p) => p.measure(t, x),
            AnyPlant::Friction(p) => p.measure(t, x),
        }
    }
    fn measure_into(&self, t: f64, x: &[f64], kin: &mut GraspKinematics) -> Result<(), SimError> {
        match self {
            AnyPlant::Rigid(p) => p.measure_into(t, x, kin),
            AnyPlant::Friction(p) => p.measure_into(t, x, kin),
        }
    }
    fn measure_holding_into(&self, t: f64, x: &[f64], kin: &mut GraspKinematics) -> Result<bool, SimError> {
        match self {
            AnyPlant::Rigid(p) => p.measure_holding_into(t, x, kin),
            AnyPlant::Friction(p) => p.measure_holding_into(t, x, kin),
        }
    }
    fn stiff_forces(&self, x: &[f64]) -> Option<crate::plant::stiff::StiffForces> {
        match self {
            AnyPlant::Rigid(p) => p.stiff_forces(x),
            AnyPlant::Friction(p) => p.stiff_forces(x),
        }
    }
    fn record_joint_angles(&self, x: &[f64], kin: &mut GraspKinematics) {
        match self {
            AnyPlant::Rigid(p) => p.record_joint_angles(x, kin),
            AnyPlant::Friction(p) => p.record_joint_angles(x, kin),
        }
    }
    fn derivative(&self, t: f64, x: &[f64], kin: &GraspKinematics, tau: &Vector6<f64>, dxdt: &mut [f64], out: &mut PlantOutputs) -> Result<(), SimError> {
        match self {
            AnyPlant::Rigid(p) => p.derivative(t, x, kin, tau, dxdt, out),
            AnyPlant::Friction(p) => p.derivative(t, x, kin, tau, dxdt, out),
        }
    }
    fn holds(&self, x: &[f64]) -> bool {
        match self {
            AnyPlant::Rigid(p) => p.holds(x),
            AnyPlant::Friction(p) => p.holds(x),
        }
    }
    fn energy(&self, x: &[f64]) -> Result<f64, SimError> {
        match self {
            AnyPlant::Rigid(p) => p.energy(x),
            AnyPlant::Friction(p) => p.energy(x),
        }
    }
    fn joint_state(&self, x: &[f64], kin: &GraspKinematics) -> ([Vector3<f64>; 2], [Vector3<f64>; 2]) {
        match self {
            AnyPlant::Rigid(p) => p.joint_state(x, kin),
            AnyPlant::Friction(p) => p.joint_state(x, kin),
        }
    }
}

/// Any controller a scenario can name.
// one value per run, matched in the hot loop: kept inline, not boxed
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone)]
pub enum AnyController {
    /// Eq. (19) or one of its reductions.
    Adaptive(AdaptiveController),
    /// Exact-model computed torque.
    ComputedTorque(ComputedTorque),
    /// τ = 0.
    Passive(Passive),
}

impl Controller for AnyController {
    fn state_dim(&self) -> usize {
        match self {
            AnyController::Adaptive(c) => c.state_dim(),
            AnyController::ComputedTorque(c) => c.state_dim(),
            AnyController::Passive(c) => c.state_dim(),
        }
    }
    fn initial_state(&self, x: &mut [f64]) {
        match self {
            AnyController::Adaptive(c) => c.initial_state(x),
            AnyController::ComputedTorque(c) => c.initial_state(x),
            AnyController::Passive(c) => c.initial_state(x),
        }
    }
    fn control(&mut self, t: f64, kin: &GraspKinematics, r: &Reference, state: &[f64], dstate: &mut [f64]) -> ControlOutputs {
        match self {
            AnyController::Adaptive(c) => c.control(t, kin, r, state, dstate),
            AnyController::ComputedTorque(c) => c.control(t, kin, r, state, dstate),
            AnyController::Passive(c) => c.control(t, kin, r, state, dstate),
        }
    }
    fn weight_norm(&self, state: &[f64]) -> f64 {
        match self {
            AnyController::Adaptive(c) => c.weight_norm(state),
            AnyController::ComputedTorque(c) => c.weight_norm(state),
            AnyController::Passive(c) => c.weight_norm(state),
        }
    }
    fn weight_count(&self) -> usize {
        match self {
            AnyController::Adaptive(c) => c.weight_count(),
            AnyController::ComputedTorque(c) => c.weight_count(),
            AnyController::Passive(c) => c.weight_count(),
        }
    }
    fn project_state(&self, state: &mut [f64]) {
        match self {
            AnyController::Adaptive(c) => c.project_state(state),
            AnyController::ComputedTorque(c) => c.project_state(state),
            AnyController::Passive(c) => c.project_state(state),
        }
    }
    fn weights_rank_one(&self) -> bool {
        match self {
            AnyController::Adaptive(c) => c.weights_rank_one(),
            AnyController::ComputedTorque(c) => c.weights_rank_one(),
            AnyController::Passive(c) => c.weights_rank_one(),
        }
    }
    fn control_factored(&mut self, t: f64, kin: &GraspKinematics, r: &Reference, state: &[f64], dstate: &mut [f64], stage: Stage) -> ControlOutputs {
        match self {
            AnyController::Adaptive(c) => c.control_factored(t, kin, r, state, dstate, stage),
            AnyController::ComputedTorque(c) => c.control_factored(t, kin, r, state, dstate, stage),
            AnyController::Passive(c) => c.control_factored(t, kin, r, state, dstate, stage),
        }
    }
    fn zero_stage_rate(&mut self, stage: usize) {
        match self {
            AnyController::Adaptive(c) => c.zero_stage_rate(stage),
            AnyController::ComputedTorque(c) => c.zero_stage_rate(stage),
            AnyController::Passive(c) => c.zero_stage_rate(stage),
        }
    }
    fn advance_weights(&self, w: &mut [f64], dt: f64) {
        match self {
            AnyController::Adaptive(c) => c.advance_weights(w, dt),
            AnyController::ComputedTorque(c) => c.advance_weights(w, dt),
            AnyController::Passive(c) => c.advance_weights(w, dt),
        }
    }
}

/// The closed loop a scenario describes.
pub type Loop = ClosedLoop<AnyPlant, AnyController>;

/// The sampled-data loop a scenario with `controller.rate` describes.
pub type DigitalLoop = SampledLoop<AnyPlant, AnyController>;

/// A validated, ready-to-run experiment.
#[derive(Debug, Clone)]
pub struct Experiment {
    /// The scenario it was built from.
    pub scenario: Scenario,
    /// The plant's (true) model.
    pub model: DualArm,
    /// The controller's nominal model.
    pub nominal: DualArm,
    /// Plant, controller and path.
    pub system: Loop,
    /// The initial closed-loop state.
    pub x0: Vec<f64>,
    /// The plant's RK4 step, s.
    pub dt: f64,
    /// Number of steps (of the continuous loop), or of control periods (with
    /// `controller.rate`): the number of samples a full run records.
    pub steps: usize,
    /// The step and where it came from (`sim.dt`, or chosen).
    pub step: Step,
    /// The sampled-data loop, with `controller.rate`; None: the continuous loop `system`.
    pub digital: Option<DigitalLoop>,
    /// Record every k-th step and the last (`sim.record_every`, 1 when omitted).
    pub record_every: usize,
    /// The integrator (`sim.integrator`).
    pub integrator: Integrator,
}

/// The most steps a run may take (`sim.duration / sim.dt`): about an hour of
/// wall time for the reference model on one core.
pub const MAX_STEPS: u64 = 1_000_000_000;

/// The most samples a run may record (about 11 GB of `timeseries.csv` at
/// 1.1 kB a row): more is refused, naming `sim.record_every`.
pub const MAX_RECORDED_SAMPLES: u64 = 10_000_000;

/// Samples recorded by a run of `steps` steps recording every `every`-th:
/// steps 0, k, 2k, ... and the end.
pub fn recorded_samples(steps: usize, every: usize) -> usize {
    let every = every.max(1);
    steps / every + 1 + (steps % every).min(1)
}

/// The step count and recording interval of `sim`, refused with the key when
/// a run could not meet them (too many steps, or too many recorded rows).
fn sim_limits(sim: &crate::scenario::SimSpec, dt: f64) -> Result<(usize, usize), ParamError> {
    let steps = (sim.duration / dt).round();
    if steps.is_nan() || steps > MAX_STEPS as f64 {
        return Err(ParamError::new(
            "sim.dt",
            format!("{dt:e}"),
            format!(
                "a step giving at most {MAX_STEPS} steps over sim.duration = {} s (this one gives {steps:.3e}); raise sim.dt or shorten sim.duration",
                sim.duration
            ),
        ));
    }
    let steps = step_count(sim.duration, dt);
    let every = match sim.record_every {
        None => 1,
        Some(0) => return Err(ParamError::new("sim.record_every", 0, "a whole number >= 1 (1 records every step)")),
        Some(k) => usize::try_from(k).unwrap_or(usize::MAX),
    };
    let rows = recorded_samples(steps, every) as u64;
    if rows > MAX_RECORDED_SAMPLES {
        let need = (steps as u64).div_ceil(MAX_RECORDED_SAMPLES - 2);
        return Err(ParamError::new(
            "sim.record_every",
            sim.record_every.map(|k| k.to_string()).unwrap_or_else(|| "(omitted: every step)".into()),
            format!("a recording interval giving at most {MAX_RECORDED_SAMPLES} samples of the {steps} steps (this one records {rows}); set sim.record_every >= {need}"),
        ));
    }
    Ok((steps, every))
}

fn vec_field<const N: usize>(field: &str, v: &[f64; N], unit: &str) -> Result<(), ParamError> {
    for (i, x) in v.iter().enumerate() {
        finite(&format!("{field}[{i}]"), *x, unit)?;
    }
    Ok(())
}

fn build_arm(spec: &ArmSpec, field: &str, gravity: f64) -> Result<Arm<3>, ParamError> {
    let links: [Link; 3] =
        spec.links.as_slice().try_into().map_err(|_| {
            ParamError::new(format!("{field}.links"), format!("{} links", spec.links.len()), "exactly 3 links (the rigid grasp needs 3-DOF arms)")
        })?;
    vec_field(&format!("{field}.base"), &spec.base, "m")?;
    Arm::new(Vector2::new(spec.base[0], spec.base[1]), links, gravity).map_err(|e| e.within(field))
}

impl Scenario {
    /// The physical model of the scenario (the plant's).
    pub fn dual_arm(&self) -> Result<DualArm, ParamError> {
        finite("gravity", self.gravity, "m/s^2")?;
        let left = build_arm(&self.arms.left, "arms.left", self.gravity)?;
        let right = build_arm(&self.arms.right, "arms.right", self.gravity)?;
        let o = &self.object;
        let object = Object::new(o.mass, o.width, o.height, o.inertia, self.gravity).map_err(|e| e.within("object"))?;
        DualArm::new([left, right], object, self.grasp.offsets, self.grasp.tip_angles, [self.arms.left.elbow, self.arms.right.elbow])
    }

    /// The planned path.
    pub fn quintic(&self) -> Result<Quintic, ParamError> {
        let t = &self.trajectory;
        Quintic::new(Vector3::from(t.start), Vector3::from(t.end), t.duration)
    }

    /// The controller's gains.
    pub fn gains(&self) -> Result<Gains, ParamError> {
        let g = &self.controller.gains;
        Gains::new(Vector6::from(g.ks), Vector3::from(g.lambda), Vector3::from(g.gamma), Vector2::from(g.gamma0))
    }

    /// The controller's squeeze (`controller.squeeze`, `controller.friction_margin`,
    /// and the pads' μ `plant.friction.friction`), validated: only the controllers
    /// with an object model have desired contact forces to squeeze.
    pub fn squeeze_law(&self) -> Result<SqueezeLaw, ParamError> {
        let c = &self.controller;
        let margin = c.friction_margin;
        if !(margin.is_finite() && (0.0..1.0).contains(&margin)) {
            return Err(ParamError::new("controller.friction_margin", margin, "a number in [0, 1)"));
        }
        match c.squeeze {
            Squeeze::Off => {}
            Squeeze::Constant(f) if !(f.is_finite() && f >= 0.0) => {
                return Err(ParamError::new("controller.squeeze", f, "\"off\", \"auto\" or a finite internal force >= 0 N"));
            }
            _ if !matches!(c.kind, ControllerKind::Paper | ControllerKind::PaperNoNn) => {
                let value = match (c.squeeze, Squeeze::NAMED.iter().find(|(_, m)| *m == c.squeeze)) {
                    (_, Some((name, _))) => format!("\"{name}\""),
                    (Squeeze::Constant(f), None) => f.to_string(),
                    (other, None) => format!("{other:?}"),
                };
                return Err(ParamError::new(
                    "controller.squeeze",
                    value,
                    format!(
                        "\"off\" for controller.kind = \"{}\", which has no desired contact forces (paper and paper-no-nn do)",
                        ControllerKind::ALL[c.kind as usize]
                    ),
                ));
            }
            Squeeze::AutoForces | Squeeze::Auto | Squeeze::Optimal => {
                crate::error::non_negative("plant.friction.friction", self.plant.friction.friction, "dimensionless")?;
                positive("plant.friction.half_width", self.plant.friction.half_width, "m")?;
            }
            Squeeze::Constant(_) => {}
        }
        let min_normal_force = c.min_normal_force.unwrap_or(crate::scenario::DEFAULT_MIN_NORMAL_FORCE);
        crate::error::non_negative("controller.min_normal_force", min_normal_force, "N")?;
        let max_normal_force = c.max_normal_force.unwrap_or(f64::INFINITY);
        if let Some(f) = c.max_normal_force {
            if !(f.is_finite() && f >= min_normal_force) {
                return Err(ParamError::new(
                    "controller.max_normal_force",
                    f,
                    format!("a finite force in N >= controller.min_normal_force = {min_normal_force}"),
                ));
            }
        }
        Ok(SqueezeLaw {
            mode: c.squeeze,
            friction: self.plant.friction.friction,
            margin,
            half_width: self.plant.friction.half_width,
            min_normal_force,
            max_normal_force,
        })
    }

    /// The controller's nominal model: the plant's with every mass and inertia
    /// divided by `1 + model.deviation`, then each body given in `model.object`
    /// and `model.arms` set to its value.
    pub fn nominal_model(&self, model: &DualArm) -> Result<DualArm, ParamError> {
        let mut nominal = model.nominal(self.model.deviation)?;
        let o = &self.model.object;
        if !o.is_empty() {
            let mass = o.mass.map(|m| positive("model.object.mass", m, "kg")).transpose()?.unwrap_or(nominal.object.mass());
            let inertia = o.inertia.map(|j| positive("model.object.inertia", j, "kg m^2")).transpose()?.unwrap_or(nominal.object.inertia());
            let ob = &nominal.object;
            nominal.object = Object::new(mass, ob.width(), ob.height(), Some(inertia), ob.gravity()).map_err(|e| e.within("model.object"))?;
        }
        for (i, (spec, side)) in [(&self.model.arms.left, "left"), (&self.model.arms.right, "right")].into_iter().enumerate() {
            if spec.is_empty() {
                continue;
            }
            nominal.arms[i] = nominal_arm(&nominal.arms[i], spec, &format!("model.arms.{side}"))?;
        }
        Ok(nominal)
    }

    /// The update-law modifications (`controller.adaptation`), validated
    /// against the controller they modify.
    fn update_law(&self, nominal: &DualArm) -> Result<UpdateLaw, ParamError> {
        let a = &self.controller.adaptation;
        if a.is_paper() {
            return Ok(UpdateLaw::default());
        }
        if !matches!(self.controller.kind, ControllerKind::Paper | ControllerKind::PaperNoNn) {
            return Err(ParamError::new(
                "controller.adaptation",
                "(given)",
                format!("controller.kind = paper or paper-no-nn, whose laws it modifies (not {:?})", self.controller.kind),
            ));
        }
        let r = &self.controller.rbf;
        let w0_norm = if self.controller.kind == ControllerKind::Paper { r.w0.abs() * ((r.nodes * 6) as f64).sqrt() } else { 0.0 };
        let law = a.law(w0_norm, Vector2::new(nominal.object.mass(), nominal.object.inertia()))?;
        if law.freeze_on_saturation && !matches!(self.actuators, Some(crate::actuators::ActuatorSpec { torque_limit: Some(_), .. })) {
            return Err(ParamError::new("controller.adaptation.freeze_on_saturation", true, "actuators.torque_limit to be set (nothing saturates without it)"));
        }
        Ok(law)
    }

    /// The control period 1/`controller.rate`, s (None: continuous-time control).
    pub fn control_period(&self) -> Result<Option<f64>, ParamError> {
        match self.controller.rate {
            None => Ok(None),
            Some(rate) => {
                positive("controller.rate", rate, "Hz")?;
                let period = 1.0 / rate;
                if period > self.sim.duration {
                    return Err(ParamError::new("controller.rate", rate, format!("a rate of at least 1/sim.duration = {} Hz", 1.0 / self.sim.duration)));
                }
                Ok(Some(period))
            }
        }
    }

    /// Validates everything and assembles the experiment. Fails with the first
    /// invalid field, or when the start pose cannot be grasped.
    pub fn build(&self) -> Result<Experiment, BuildError> {
        crate::limits::check_ranges(self)?;
        let sim = &self.sim;
        positive("sim.duration", sim.duration, "s")?;
        if let Some(dt) = sim.dt {
            positive("sim.dt", dt, "s")?;
            if dt > sim.duration {
                return Err(ParamError::new("sim.dt", dt, format!("a step no longer than sim.duration = {} s", sim.duration)).into());
            }
        }
        vec_field("sim.initial_offset", &sim.initial_offset, "m or rad")?;
        if let Some(dt) = sim.dt {
            // before building anything: a step count no run could meet is refused up front
            sim_limits(sim, dt)?;
        }
        positive("plant.sigma_min", self.plant.sigma_min, "m")?;
        let period = self.control_period()?;
        if period.is_none() {
            for (given, key) in [(self.sensors.is_some(), "sensors"), (self.actuators.is_some(), "actuators")] {
                if given {
                    return Err(ParamError::new(key, "(given)", "controller.rate to be set: sensors and drives act at the control instants").into());
                }
            }
        }
        let model = self.dual_arm()?;
        let nominal = self.nominal_model(&model)?;
        let trajectory = self.quintic()?;
        let gains = self.gains()?;
        let plant = match self.plant.kind {
            PlantKind::Rigid => AnyPlant::Rigid(RigidGrasp::new(model.clone(), self.plant.sigma_min)),
            PlantKind::Friction => {
                self.plant.friction.validate("plant.friction")?;
                AnyPlant::Friction(FrictionPlant::new(model.clone(), self.plant.friction, self.plant.sigma_min))
            }
        };
        let squeeze = self.squeeze_law()?;
        let law = self.update_law(&nominal)?;
        let r = &self.controller.rbf;
        let network = || -> Result<NetworkPart, ParamError> {
            finite("controller.rbf.w0", r.w0, "")?;
            Ok(NetworkPart { net: RbfNetwork::new(r.nodes, r.centre_min, r.centre_max, r.width, r.rate)?, w0: r.w0 })
        };
        let variant = self.controller.variant;
        let adaptive = |network: Option<NetworkPart>| {
            AnyController::Adaptive(AdaptiveController::new(nominal.clone(), gains, variant, network, true).with_squeeze(squeeze).with_update_law(law))
        };
        let controller = match self.controller.kind {
            ControllerKind::Paper => adaptive(Some(network()?)),
            ControllerKind::PaperNoNn => adaptive(None),
            ControllerKind::Eq14 => AnyController::Adaptive(AdaptiveController::new(nominal.clone(), gains, variant, None, false)),
            ControllerKind::ComputedTorque => AnyController::ComputedTorque(ComputedTorque::new(model.clone(), gains)),
            ControllerKind::Passive => AnyController::Passive(Passive),
        };
        let system = ClosedLoop::new(plant, controller, trajectory);
        let z0 = trajectory.start() + Vector3::from(sim.initial_offset);
        let x0 = system.initial_state(&z0).map_err(|e| BuildError::Start(e.cause))?;
        self.check_finite_start(&system, &x0)?;
        let xp0 = &x0[..system.plant_dim()];
        let (bound, suggested) = match (&system.plant, sim.integrator) {
            (AnyPlant::Friction(p), Integrator::Rk4) => (Some(p.stable_step(xp0)), Some(p.suggested_step(Integrator::Rk4, xp0))),
            (AnyPlant::Friction(p), Integrator::Ros2) => (None, Some(p.suggested_step(Integrator::Ros2, xp0))),
            (AnyPlant::Rigid(_), _) => (None, None),
        };
        if period.is_some() && sim.integrator != Integrator::Rk4 {
            return Err(ParamError::new("sim.integrator", "ros2", "\"rk4\" with controller.rate (the sampled loop's plant sub-steps are RK4)").into());
        }
        let step = choose_step(sim.dt, period, bound, suggested)?;
        let mut scenario = self.clone();
        // the written scenario holds the step the run took
        scenario.sim.dt = Some(step.dt);
        let (steps, record_every) = sim_limits(sim, step.dt)?;
        let mut ex = Experiment { scenario, model, nominal, system, x0, dt: step.dt, steps, record_every, integrator: sim.integrator, step, digital: None };
        if let Some(period) = period {
            ex.steps = step_count(sim.duration, period);
            let sensors = self.sensors.as_ref().map(|s| Sensors::new(s, sim.seed.unwrap_or(0), period)).transpose()?;
            let actuators = self.actuators.as_ref().map(|a| Actuators::new(a, period)).transpose()?.unwrap_or_else(Actuators::ideal);
            let view = ex.system.clone();
            ex.digital = Some(SampledLoop::new(
                view,
                ex.plant_stepper(),
                ex.discrete_controller(),
                sensors,
                actuators,
                law.freeze_on_saturation,
                ex.nominal.clone(),
                self.plant.sigma_min,
            ));
        }
        Ok(ex)
    }
}

fn nominal_arm(arm: &Arm<3>, spec: &NominalArm, field: &str) -> Result<Arm<3>, ParamError> {
    let mut links = *arm.links();
    for k in 0..3 {
        if let Some(m) = spec.masses {
            links[k].mass = positive(&format!("{field}.masses[{k}]"), m[k], "kg")?;
        }
        if let Some(j) = spec.inertias {
            links[k].inertia = positive(&format!("{field}.inertias[{k}]"), j[k], "kg m^2")?;
        }
    }
    Arm::new(arm.base(), links, arm.gravity()).map_err(|e| e.within(field))
}

impl Scenario {
    /// Evaluates the closed loop once at t = 0 (on a copy): a non-finite value
    /// there comes from the parameters alone, so it is a configuration error
    /// that names the values farthest from the reference scenario.
    fn check_finite_start(&self, system: &Loop, x0: &[f64]) -> Result<(), BuildError> {
        let mut trial = system.clone();
        let mut dxdt = vec![0.0; x0.len()];
        match trial.derivative(0.0, x0, &mut dxdt) {
            Err(SimError { cause: crate::error::PoseError::NonFinite { what }, .. }) => {
                let suspects = crate::limits::farthest_from_reference(self, 3);
                Err(BuildError::NonFiniteStart { what, suspects: suspects.join(", ") })
            }
            _ => Ok(()),
        }
    }
}

/// Why a scenario cannot be run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BuildError {
    /// A parameter is invalid.
    #[error(transparent)]
    Param(#[from] ParamError),
    /// The start pose cannot be grasped.
    #[error("the start pose z_d(0) + sim.initial_offset cannot be grasped: {0}")]
    Start(crate::error::PoseError),
    /// The closed loop is not finite at t = 0: the parameters overflow the model.
    #[error("at t = 0 the model gives a non-finite value in {what}, from the parameters alone; the values farthest from the reference scenario: {suspects}")]
    NonFiniteStart {
        /// The quantity that is not finite.
        what: &'static str,
        /// `field = value (reference r)` of the most suspect parameters.
        suspects: String,
    },
}

impl Experiment {
    /// Runs the whole experiment, handing every step (or control period) to
    /// `observer`. On a numerical failure the observer has seen every step before it.
    pub fn run<O: Observer<Loop>>(&mut self, observer: &mut O) -> Result<(), SimError> {
        let mut x = self.x0.clone();
        match &mut self.digital {
            None => simulate_with(self.integrator, &mut self.system, &mut x, 0.0, self.dt, self.steps, observer),
            Some(d) => {
                let np = self.system.plant_dim();
                d.run(&mut x[..np], self.steps, observer)
            }
        }
    }

    /// The control period, s: 1/`controller.rate`, or the step of the continuous loop.
    pub fn control_period(&self) -> f64 {
        self.step.substeps as f64 * self.step.dt
    }

    /// The plant alone, advanced one control period at a time under a held τ
    /// ([`PlantStepper`]; `step.substeps` RK4 sub-steps of `dt`). Its state
    /// starts as `x0[..system.plant_dim()]`.
    pub fn plant_stepper(&self) -> PlantStepper<AnyPlant> {
        PlantStepper::new(self.system.plant.clone(), self.step)
    }

    /// The scenario's controller stepped at the control period, from its
    /// initial state ([`DiscreteController`]).
    pub fn discrete_controller(&self) -> DiscreteController<AnyController> {
        DiscreteController::new(self.system.controller.clone(), self.system.trajectory, self.control_period())
    }

    /// An empty summary for this experiment's run ([`Summary::start`]),
    /// counting each joint's saturated samples when the drives have a torque limit.
    pub fn summary_start(&self) -> Summary {
        let limit = self.digital.as_ref().filter(|d| d.actuators.has_torque_limit()).map(|d| (*d.actuators.torque_limit()).into());
        Summary::start().with_torque_limit(limit)
    }

    /// The summary of a run's samples ([`Experiment::summary_start`], then each sample).
    pub fn summarise(&self, samples: &[Sample]) -> Summary {
        let mut s = self.summary_start();
        for row in samples {
            s.add(row);
        }
        s.finish()
    }

    /// One line on the integration for a run's header: "3000 steps of 0.001 s",
    /// with where the step came from when it was chosen from the pads' bound,
    /// and the control rate with its sub-steps.
    pub fn describe_steps(&self) -> String {
        use crate::sim::step::StepSource;
        let source = match self.step.source {
            StepSource::PlantRule(_) => format!(" ({})", self.step.source.describe()),
            _ => String::new(),
        };
        match &self.digital {
            None => format!("{} steps of {} s{source}", self.steps, self.dt),
            Some(_) => format!(
                "controller at {} Hz: {} periods of {} s, plant {} RK4 sub-steps of {} s{}",
                self.scenario.controller.rate.unwrap_or(0.0),
                self.steps,
                self.control_period(),
                self.step.substeps,
                self.dt,
                if source.is_empty() && self.step.source == StepSource::Given { " (sim.dt)".into() } else { source }
            ),
        }
    }
}
