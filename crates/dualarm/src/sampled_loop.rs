//! The closed loop at a control rate (docs/model.md, *Sampled control and
//! sensors*): for each period k, at t_k = k T,
//!
//! 1. the sensors read the true state ([`crate::sensors`]; exact without them,
//!    and no longer read once the object is released: τ is then zero);
//! 2. the controller computes τ_c,k and its states' rates from that
//!    measurement and the reference sampled at t_k;
//! 3. the drives turn τ_c,k into the applied τ_k ([`crate::actuators`]);
//! 4. τ_k is held while the plant takes its RK4 sub-steps over [t_k, t_k + T)
//!    ([`crate::sim::sampled::PlantStepper`]);
//! 5. the controller's states take one Euler step (none while frozen: a drive
//!    saturated with `freeze_on_saturation`, or the object was released).
//!
//! One sample per period goes to the observer, taken at t_k, and one more at
//! the end, t_N = N T (its τ is the one the controller would apply next): the true state,
//! the reference, the controller's outputs with the applied τ_k (the torque
//! of the following period), its states before their update, and the plant's
//! contact wrenches under τ_k. The observer sees a [`ClosedLoop`] of the same
//! plant and controller whose outputs are that sample, so the recorders of
//! the continuous loop work unchanged.

use nalgebra::Vector6;

use crate::actuators::Actuators;
use crate::closed_loop::ClosedLoop;
use crate::control::discrete::DiscreteController;
use crate::control::Controller;
use crate::error::SimError;
use crate::model::{DualArm, GraspKinematics};
use crate::plant::Plant;
use crate::sensors::{measurement_kinematics, Sensors};
use crate::sim::sampled::{Observation, PlantStepper};
use crate::sim::Observer;

/// Plant, digital controller, sensors and drives.
#[derive(Debug, Clone)]
pub struct SampledLoop<P, C> {
    /// What observers see (its outputs are set to each sample).
    pub view: ClosedLoop<P, C>,
    /// The plant, stepped under held torques.
    pub stepper: PlantStepper<P>,
    /// The controller at its rate.
    pub controller: DiscreteController<C>,
    /// The sensors; None: the controller reads the true state.
    pub sensors: Option<Sensors>,
    /// The drives.
    pub actuators: Actuators,
    /// Freeze adaptation in a period where a drive saturates.
    pub freeze_on_saturation: bool,
    /// The kinematic model the measurement is interpreted with (the controller's geometry).
    geometry: DualArm,
    sigma_threshold: f64,
    true_kin: GraspKinematics,
    measured_kin: GraspKinematics,
    /// The sample's state: plant then controller.
    x: Vec<f64>,
}

impl<P: Plant + Clone, C: Controller + Clone> SampledLoop<P, C> {
    /// Assembles the loop; `geometry` and `sigma_threshold` interpret the sensors' measurement.
    pub fn new(
        view: ClosedLoop<P, C>,
        stepper: PlantStepper<P>,
        controller: DiscreteController<C>,
        sensors: Option<Sensors>,
        actuators: Actuators,
        freeze_on_saturation: bool,
        geometry: DualArm,
        sigma_threshold: f64,
    ) -> Self {
        let n = crate::sim::System::dim(&view);
        Self {
            view,
            stepper,
            controller,
            sensors,
            actuators,
            freeze_on_saturation,
            geometry,
            sigma_threshold,
            true_kin: GraspKinematics::default(),
            measured_kin: GraspKinematics::default(),
            x: vec![0.0; n],
        }
    }

    /// Runs `periods` control periods from the plant state `x_plant` (the
    /// controller from its current state), handing each sample to `observer`,
    /// and the state at the end (`periods + 1` samples in all).
    /// On a failure the observer has seen every period before it and `x0_plant`
    /// holds the last good plant state.
    pub fn run<O: Observer<ClosedLoop<P, C>>>(&mut self, x_plant: &mut [f64], periods: usize, observer: &mut O) -> Result<(), SimError> {
        let np = x_plant.len();
        let period = self.stepper.period();
        for k in 0..=periods {
            let t = k as f64 * period;
            let holds = self.stepper.plant().measure(t, x_plant, &mut self.true_kin)?;
            let kin = match &mut self.sensors {
                // Once the object is lost the controller lets go (τ = 0 below) and
                // its sensors are no longer read: a measured pose of the limp arms
                // (quantised q may be exactly singular) must not end the run.
                Some(s) if holds => {
                    let (q, q_dot) = self.stepper.plant().joint_state(x_plant, &self.true_kin);
                    let obs = Observation { t, q, q_dot, z: self.true_kin.z, z_dot: self.true_kin.z_dot, wrench: Default::default(), held: holds };
                    let m = s.measure(&obs, &self.geometry);
                    measurement_kinematics(&self.geometry, &m, self.sigma_threshold, &mut self.measured_kin).map_err(|cause| SimError { t, cause })?;
                    &self.measured_kin
                }
                _ => &self.true_kin,
            };
            let mut control = self.controller.evaluate(t, kin);
            let (applied, saturated) = self.actuators.apply(&control.tau);
            // a released object: the controller lets go and stops adapting (as in the continuous loop)
            control.tau = if holds { applied } else { Vector6::zeros() };
            let adapt = holds && !(saturated && self.freeze_on_saturation);
            self.x[..np].copy_from_slice(x_plant);
            self.x[np..].copy_from_slice(self.controller.state());
            let reference = *self.controller.reference();
            let (view, x, true_kin) = (&mut self.view, &self.x, &self.true_kin);
            let mut record = |plant: &crate::plant::PlantOutputs| {
                let out = view.outputs_mut();
                out.t = t;
                out.kin = *true_kin;
                out.reference = reference;
                out.control = control;
                out.plant = *plant;
                observer.observe(t, x, view);
            };
            if k == periods {
                record(self.stepper.outputs_at(t, x_plant, &control.tau)?);
                break;
            }
            self.stepper.advance_observed(t, x_plant, &control.tau, record)?;
            if adapt {
                self.controller.advance_states();
            }
            crate::sim::interrupted(observer, (k + 1) as f64 * period)?;
        }
        Ok(())
    }
}
