//! From a [`Scenario`] to an [`Experiment`]: every key validated where it
//! enters, the plant, the controller and the path assembled, the step chosen.

use nalgebra::{Vector2, Vector3, Vector6};

use super::{recorded_samples, AnyController, AnyPlant, Experiment, Loop, MAX_RECORDED_SAMPLES, MAX_STEPS};
use crate::actuators::Actuators;
use crate::arm::{Arm, Link};
use crate::closed_loop::ClosedLoop;
use crate::control::adaptive::{AdaptiveController, NetworkPart};
use crate::control::computed_torque::ComputedTorque;
use crate::control::discretization::Discretization;
use crate::control::object_law::{Identification, ObjectLaw, RegressorSource};
use crate::control::rbf::RbfNetwork;
use crate::control::squeeze::{Squeeze, SqueezeLaw};
use crate::control::update_law::UpdateLaw;
use crate::control::{Gains, Passive};
use crate::error::{finite, positive, ParamError, SimError};
use crate::model::DualArm;
use crate::object::Object;
use crate::plant::pad_plant::PadPlant;
use crate::plant::rigid::RigidGrasp;
use crate::sampled_loop::SampledLoop;
use crate::scenario::{ArmSpec, ControllerKind, NominalArm, PlantKind, Scenario};
use crate::sensors::Sensors;
use crate::sim::step::choose_step;
use crate::sim::{step_count, Integrator, System};
use crate::trajectory::{Excitation, Path, Quintic};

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

    /// The planned path's quintic (without the identification motion).
    pub fn quintic(&self) -> Result<Quintic, ParamError> {
        let t = &self.trajectory;
        Quintic::new(Vector3::from(t.start), Vector3::from(t.end), t.duration)
    }

    /// The planned path: the quintic, after the identification motion
    /// `trajectory.excitation` when given.
    pub fn path(&self) -> Result<Path, ParamError> {
        let q = self.quintic()?;
        match &self.trajectory.excitation {
            None => Ok(q.into()),
            Some(e) => Ok(Path::Excited(Excitation::new(q.start(), Vector3::from(e.amplitude), e.cycles, e.duration)?, q)),
        }
    }

    /// The object law (`controller.object_law`, `[controller.identification]`),
    /// validated against the controller kind, the nominal model and the control period.
    pub fn object_law(&self, nominal: &DualArm, period: Option<f64>) -> Result<Option<Identification>, ParamError> {
        let c = &self.controller;
        if !c.object_law.is_paper() {
            if !matches!(c.kind, ControllerKind::Paper | ControllerKind::PaperNoNn) {
                return Err(ParamError::new(
                    "controller.object_law",
                    format!("\"{}\"", ObjectLaw::ALL[c.object_law as usize]),
                    format!(
                        "\"paper\" for controller.kind = \"{}\", which has no object model (paper and paper-no-nn do)",
                        ControllerKind::ALL[c.kind as usize]
                    ),
                ));
            }
            for (given, key) in [(c.adaptation.sigma0_min.is_some(), "sigma0_min"), (c.adaptation.sigma0_max.is_some(), "sigma0_max")] {
                if given {
                    return Err(ParamError::new(
                        format!("controller.adaptation.{key}"),
                        "(given)",
                        "controller.object_law = \"paper\" (the learning laws keep (M^, J^) in the physically consistent set by projection instead)",
                    ));
                }
            }
        }
        let gamma0 = self.gains()?.gamma0;
        let law = c.identification.identification(c.object_law, nominal, period)?.map(|l| l.with_tracking_gain(&gamma0));
        // a measured velocity that lags (filtered q̇, pose from the joints): the measured regression lags alike
        Ok(match (law, period, self.sensors.as_ref()) {
            (Some(l), Some(t), Some(s)) if l.regressor() == RegressorSource::Measured => Some(match s.velocity_lag_alpha(t) {
                Some(alpha) => l.with_velocity_lag(t, alpha),
                None => l,
            }),
            (l, _, _) => l,
        })
    }

    /// The discretisation (`controller.discretization`), validated: a design of
    /// the sampled loop (needs `controller.rate`), for the adaptive controllers.
    pub fn discretization(&self, period: Option<f64>) -> Result<Discretization, ParamError> {
        let c = &self.controller;
        let d = c.discretization;
        if d.is_euler() {
            return Ok(d);
        }
        let name = format!("\"{}\"", Discretization::ALL[d as usize]);
        if d == Discretization::Implicit {
            // the design is in the library for the analysis of sampled_stability, not yet for runs
            return Err(ParamError::new(
                "controller.discretization",
                name,
                "\"euler\" (the implicit design is not validated yet: its sampled-loop bound predicts stability only above 86.8 Hz on the reference, not the 50 Hz it aims at; docs/digital-control.md, The implicit design)",
            ));
        }
        if period.is_none() {
            return Err(ParamError::new(
                "controller.discretization",
                name,
                "\"euler\" without controller.rate (a discretisation is a design of the sampled loop)",
            ));
        }
        if !matches!(c.kind, ControllerKind::Paper | ControllerKind::PaperNoNn | ControllerKind::Eq14) {
            return Err(ParamError::new(
                "controller.discretization",
                name,
                format!(
                    "\"euler\" for controller.kind = \"{}\" (the designs discretise eq. 19 and its reductions paper, paper-no-nn, eq14)",
                    ControllerKind::ALL[c.kind as usize]
                ),
            ));
        }
        Ok(d)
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
        let trajectory = self.path()?;
        let gains = self.gains()?;
        let plant = match self.plant.kind {
            PlantKind::Rigid => AnyPlant::Rigid(RigidGrasp::new(model.clone(), self.plant.sigma_min)),
            PlantKind::Friction => {
                self.plant.friction.validate("plant.friction")?;
                AnyPlant::Pads(PadPlant::new(model.clone(), self.plant.friction, self.plant.sigma_min))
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
        let object_law = self.object_law(&nominal, period)?;
        let design = self.discretization(period)?;
        let adaptive = |network: Option<NetworkPart>| {
            let c = AdaptiveController::new(nominal.clone(), gains, variant, network, true).with_squeeze(squeeze).with_update_law(law);
            AnyController::Adaptive(c.with_object_law(object_law.clone()).with_discretization(design, period.unwrap_or(0.0)))
        };
        let controller = match self.controller.kind {
            ControllerKind::Paper => adaptive(Some(network()?)),
            ControllerKind::PaperNoNn => adaptive(None),
            ControllerKind::Eq14 => AnyController::Adaptive(
                AdaptiveController::new(nominal.clone(), gains, variant, None, false).with_discretization(design, period.unwrap_or(0.0)),
            ),
            ControllerKind::ComputedTorque => AnyController::ComputedTorque(ComputedTorque::new(model.clone(), gains)),
            ControllerKind::Passive => AnyController::Passive(Passive),
        };
        let system = ClosedLoop::new(plant, controller, trajectory);
        let z0 = trajectory.start() + Vector3::from(sim.initial_offset);
        let x0 = system.initial_state(&z0).map_err(|e| BuildError::Start(e.cause))?;
        self.check_finite_start(&system, &x0)?;
        let xp0 = &x0[..system.plant_dim()];
        let (bound, suggested) = match (&system.plant, sim.integrator) {
            (AnyPlant::Pads(p), Integrator::Rk4) => (Some(p.stable_step(xp0)), Some(p.suggested_step(Integrator::Rk4, xp0))),
            (AnyPlant::Pads(p), i) => (None, Some(p.suggested_step(i, xp0))),
            (AnyPlant::Rigid(_), _) => (None, None),
        };
        if period.is_some() && sim.integrator != Integrator::Rk4 {
            return Err(
                ParamError::new("sim.integrator", sim.integrator.name(), "\"rk4\" with controller.rate (the sampled loop's plant sub-steps are RK4)").into()
            );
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
