//! The predicted critical rate of a scenario's sampled loop
//! (`dualarm::sampled_stability`; docs/digital-control.md#why-about-175-hz):
//! the lowest control rate at which eq. (19), linearised at every pose of the
//! path, is stable, with the scenario's `sensors.delay` and
//! `controller.discretization`.
//!
//! `cargo run --release -p dualarm-io --example critical_rate -- [--set KEY=VALUE]...`
//! prints `critical_rate_hz <rate> at_s <t>` (0 Hz: stable down to 1 Hz).

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut sets = Vec::new();
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--set" => sets.push(args.next().ok_or("--set needs KEY=VALUE")?),
            other => return Err(format!("unexpected argument {other:?} (only --set KEY=VALUE)").into()),
        }
    }
    let scenario = dualarm_io::scenario::load(None, &sets)?;
    // the prediction is for the sampled loop: build without the rate and sensors if given
    let mut continuous = scenario.clone();
    let delay = scenario.sensors.map_or(0, |s| s.delay);
    let design = scenario.controller.discretization;
    continuous.controller.rate = None;
    continuous.controller.discretization = Default::default();
    continuous.sensors = None;
    continuous.actuators = None;
    let ex = continuous.build()?;
    let c = dualarm::sampled_stability::critical_rate(&ex, 400, delay, design).ok_or("no prediction for this controller kind")?;
    println!("critical_rate_hz {} at_s {}", c.rate, c.at);
    Ok(())
}
