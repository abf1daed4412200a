//! The plant's integration step: given by `sim.dt` or chosen here, in one
//! place, from the plant's RK4 stability bound and the accuracy the reference
//! run was made with (docs/model.md, *Sampled control and sensors*). With a
//! control rate the step is a sub-step of the control period, which it must
//! divide a whole number of times.

use crate::error::{positive, ParamError};

/// The reference run's step, s: accurate for the rigid grasp (RK4 error ~1e-12 m,
/// docs/paper-reproduction.md) and the step every rigid run without `sim.dt` takes.
pub const REFERENCE_STEP: f64 = 1e-3;

/// Where the step came from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepSource {
    /// Given by `sim.dt`.
    Given,
    /// Chosen: the reference step on a plant without a stiff contact.
    Reference,
    /// Chosen by the plant's own step rule (`PadPlant::suggested_step`:
    /// from its RK4 stability bound and accuracy, per integrator); the bound, s, when RK4.
    PlantRule(Option<f64>),
}

/// The integration step of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Step {
    /// RK4 step of the plant, s.
    pub dt: f64,
    /// Plant steps per control period (1 without a control rate).
    pub substeps: usize,
    /// Where `dt` came from.
    pub source: StepSource,
}

impl StepSource {
    /// One phrase for a run's header: "sim.dt", "auto: ...".
    pub fn describe(&self) -> String {
        match self {
            StepSource::Given => "sim.dt".into(),
            StepSource::Reference => format!("auto: the reference step {REFERENCE_STEP} s"),
            StepSource::PlantRule(Some(b)) => format!("auto: the pad plant's step rule, RK4 stability bound {b:.3e} s"),
            StepSource::PlantRule(None) => "auto: the pad plant's step rule".into(),
        }
    }
}

/// The plant step: `given` (`sim.dt`), else `suggested` (the plant's own
/// rule, s; None for a plant without a stiff contact: the reference step).
/// `stability_bound` is the plant's RK4 bound, s (None without one).
/// With a control `period` (s) the step divides it: the chosen step is
/// `period / ceil(period / h_max)`, a given one must fit a whole number of
/// times. A given step above the stability bound is refused with the bound.
pub fn choose_step(given: Option<f64>, period: Option<f64>, stability_bound: Option<f64>, suggested: Option<f64>) -> Result<Step, ParamError> {
    if let Some(dt) = given {
        positive("sim.dt", dt, "s")?;
        if let Some(bound) = stability_bound {
            if dt > bound {
                return Err(ParamError::new(
                    "sim.dt",
                    dt,
                    format!("a step <= {bound:.3e} s, the RK4 stability bound of the pad contact (plant.friction stiffness and damping); leave sim.dt out to have one chosen ({:.3e} s here)", suggested.unwrap_or(bound)),
                ));
            }
        }
        let substeps = match period {
            None => 1,
            Some(p) => {
                let n = (p / dt).round();
                if !(n >= 1.0 && (n * dt - p).abs() <= 1e-9 * p) {
                    return Err(ParamError::new(
                        "sim.dt",
                        dt,
                        format!("a step that divides the control period 1/controller.rate = {p} s a whole number of times (for example {p} s or {} s), or leave sim.dt out", p / (p / dt).ceil()),
                    ));
                }
                n as usize
            }
        };
        return Ok(Step { dt, substeps, source: StepSource::Given });
    }
    let (h_max, source) = match suggested {
        Some(h) if h < REFERENCE_STEP => (h, StepSource::PlantRule(stability_bound)),
        _ => (REFERENCE_STEP, StepSource::Reference),
    };
    match period {
        None => {
            let dt = if matches!(source, StepSource::Reference) { REFERENCE_STEP } else { h_max };
            Ok(Step { dt, substeps: 1, source })
        }
        Some(p) => {
            let n = (p / h_max * (1.0 - 1e-12)).ceil().max(1.0);
            Ok(Step { dt: p / n, substeps: n as usize, source })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chosen_steps() {
        let s = choose_step(None, None, None, None).unwrap();
        assert_eq!((s.dt, s.substeps, s.source), (1e-3, 1, StepSource::Reference));
        let s = choose_step(None, Some(1.0 / 1000.0), None, None).unwrap();
        assert_eq!((s.dt, s.substeps), (1e-3, 1));
        let s = choose_step(None, Some(1.0 / 250.0), None, None).unwrap();
        assert_eq!((s.dt, s.substeps), (1e-3, 4));
        let s = choose_step(None, None, Some(2.7e-4), Some(1e-4)).unwrap();
        assert_eq!((s.dt, s.source), (1e-4, StepSource::PlantRule(Some(2.7e-4))));
        let s = choose_step(None, Some(1e-3), Some(2.7e-4), Some(1.5e-4)).unwrap();
        assert_eq!(s.substeps, 7);
        assert!(s.dt <= 1.5e-4 && (s.dt * 7.0 - 1e-3).abs() < 1e-18);
    }

    #[test]
    fn given_steps_are_checked() {
        assert_eq!(choose_step(Some(5e-4), Some(1e-3), None, None).unwrap().substeps, 2);
        let e = choose_step(Some(3e-4), Some(1e-3), None, None).unwrap_err();
        assert!(e.field == "sim.dt" && e.expected.contains("divides the control period"), "{e}");
        let e = choose_step(Some(1e-3), None, Some(2.7e-4), Some(1e-4)).unwrap_err();
        assert!(e.expected.contains("stability bound") && e.expected.contains("2.700e-4"), "{e}");
        assert!(choose_step(Some(0.0), None, None, None).is_err());
    }
}
