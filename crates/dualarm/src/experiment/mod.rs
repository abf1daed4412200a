//! A validated, ready-to-run experiment ([`Experiment`], built from a
//! [`crate::Scenario`] by [`Scenario::build`]), and running it.

mod any;
mod build;
mod factored_rk4;
mod factored_rosw;

pub use any::{AnyController, AnyPlant, DigitalLoop, Loop};
pub use build::BuildError;
pub use factored_rk4::FactoredRk4;
pub use factored_rosw::FactoredRosW;

use nalgebra::Vector3;

use crate::control::discrete::DiscreteController;
use crate::error::SimError;
use crate::model::DualArm;
use crate::record::{Sample, Summary};
use crate::scenario::Scenario;
use crate::sim::sampled::PlantStepper;
use crate::sim::step::Step;
use crate::sim::{simulate, simulate_with, Integrator, Observer};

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

impl Experiment {
    /// Runs the whole experiment, handing every step (or control period) to
    /// `observer`. On a numerical failure the observer has seen every step before it.
    pub fn run<O: Observer<Loop>>(&mut self, observer: &mut O) -> Result<(), SimError> {
        let mut x = self.x0.clone();
        match &mut self.digital {
            None => match (self.integrator, FactoredRk4::new(&self.system)) {
                // the paper's network law: Ŵ in factored form, the same RK4 rounded differently
                (Integrator::Rk4, Some(mut rk)) => rk.simulate(&mut self.system, &mut x, 0.0, self.dt, self.steps, observer),
                (Integrator::Rk4, None) => simulate(&mut self.system, &mut x, 0.0, self.dt, self.steps, observer),
                (Integrator::Rosw, _) => match FactoredRosW::new(&self.system) {
                    Some(mut w) => w.simulate(&mut self.system, &mut x, 0.0, self.dt, self.steps, observer),
                    None => simulate_with(Integrator::Rosw, &mut self.system, &mut x, 0.0, self.dt, self.steps, observer),
                },
                (integrator, _) => simulate_with(integrator, &mut self.system, &mut x, 0.0, self.dt, self.steps, observer),
            },
            Some(d) => {
                let np = self.system.plant_dim();
                d.run(&mut x[..np], self.steps, observer)
            }
        }
    }

    /// The pose the run starts from, `z_d(0) + sim.initial_offset`: a loop of
    /// one's own (another controller) starts from
    /// `ClosedLoop::initial_state(&ex.start_pose())`, its own state vector.
    pub fn start_pose(&self) -> Vector3<f64> {
        self.system.trajectory.start() + Vector3::from(self.scenario.sim.initial_offset)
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
