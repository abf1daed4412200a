//! Shared set-up of the benchmarks: the reference scenario and a state on its path.

use dualarm::experiment::Experiment;
use dualarm::sim::rk4::Rk4;
use dualarm::Scenario;

/// Time of the benchmarked state, s: mid-path, where errors, rates and the
/// adapted weights are all non-trivial.
pub const T_STATE: f64 = 1.0;

/// The reference experiment and its closed-loop state at [`T_STATE`], reached
/// by integrating from the start (RK4, dt = 1 ms).
pub fn reference_state() -> (Experiment, Vec<f64>) {
    let ex = Scenario::default().build().expect("the reference scenario builds");
    let mut sys = ex.system.clone();
    let mut x = ex.x0.clone();
    let mut rk = Rk4::new(x.len());
    let steps = (T_STATE / ex.dt).round() as usize;
    for k in 0..steps {
        rk.step(&mut sys, k as f64 * ex.dt, &mut x, ex.dt).expect("the reference run does not fail");
    }
    (ex, x)
}
