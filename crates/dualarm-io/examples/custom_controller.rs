//! A controller of one's own, end to end: the paper's adaptive controller
//! (eq. 19) with every joint torque saturated at ±`TAU_MAX`, run on the
//! reference scenario through `Controller` + `ClosedLoop`, written to a run
//! folder by the library's `RunWriter` (the same files as `dualarm run`), and
//! then reported with `dualarm report DIR`.
//!
//! `cargo run --release -p dualarm-io --example custom_controller [DIR] [TAU_MAX]`
//! (default `runs/saturated`, 200 N m).

use std::path::PathBuf;

use dualarm::closed_loop::ClosedLoop;
use dualarm::control::{ControlOutputs, Controller};
use dualarm::model::GraspKinematics;
use dualarm::sim::simulate;
use dualarm::trajectory::Reference;
use dualarm_io::run_folder::RunWriter;

/// Any controller, its torques clipped to ±`limit` joint by joint.
struct Saturated<C> {
    inner: C,
    limit: f64,
}

impl<C: Controller> Controller for Saturated<C> {
    fn state_dim(&self) -> usize {
        self.inner.state_dim()
    }
    fn initial_state(&self, x: &mut [f64]) {
        self.inner.initial_state(x)
    }
    fn control(&mut self, t: f64, kin: &GraspKinematics, r: &Reference, state: &[f64], dstate: &mut [f64]) -> ControlOutputs {
        let mut out = self.inner.control(t, kin, r, state, dstate);
        out.tau = out.tau.map(|tau| tau.clamp(-self.limit, self.limit));
        out
    }
    fn project_state(&self, state: &mut [f64]) {
        self.inner.project_state(state)
    }
    fn weight_norm(&self, state: &[f64]) -> f64 {
        self.inner.weight_norm(state)
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let dir = PathBuf::from(args.get(1).map_or("runs/saturated", String::as_str));
    let tau_max: f64 = args.get(2).map_or(Ok(200.0), |s| s.parse())?;

    // the reference scenario (a partial TOML would do: dualarm_io::scenario::from_toml_str)
    let scenario = dualarm_io::scenario::from_toml_str("name = \"saturated\"\n", None)?;
    let ex = scenario.build()?;
    // the scenario's plant and path, the paper's controller inside the saturation
    let mut system = ClosedLoop::new(ex.system.plant.clone(), Saturated { inner: ex.system.controller.clone(), limit: tau_max }, ex.system.trajectory);
    let mut x = system.initial_state(&ex.start_pose())?;

    // the folder of the experiment the loop came from: its resolved scenario, its planned steps
    let mut writer = RunWriter::create(&dir, &ex, true)?.with_controller_name(&format!("paper, |tau| <= {tau_max} N m"));
    let start = std::time::Instant::now();
    let result = simulate(&mut system, &mut x, 0.0, ex.dt, ex.steps, &mut writer);
    let run = writer.finish(&result, start.elapsed().as_secs_f64())?.commit()?;

    let s = &run.summary;
    println!("saturated at {tau_max} N m: status {}, {} rows in {}", run.status(), run.rows, run.dir.display());
    println!("max |e| = {:.3e} m, {:.3e} m, {:.3e} rad; max |tau| = {:.1} N m", s.max_abs_error[0], s.max_abs_error[1], s.max_abs_error[2], s.max_abs_torque);
    println!("figures and report.html: dualarm report {}", run.dir.display());
    Ok(())
}
