//! Options shared by the subcommands.

use std::path::PathBuf;

use clap::Args;
use dualarm_report::Window;
use dualarm_study::source::ScenarioSource;

/// Which scenario, and what to change in it.
#[derive(Debug, Clone, Args)]
pub struct ScenarioArgs {
    /// Scenario file (TOML). It may be partial: every key it leaves out takes
    /// the reference value (`dualarm keys` lists them). Default: the built-in
    /// scenarios/paper.toml, the paper's experiment.
    #[arg(value_name = "SCENARIO")]
    pub scenario: Option<PathBuf>,

    /// Override one key, after the file: a dotted path and a TOML literal,
    /// e.g. `--set sim.dt=1e-4`, `--set sim.initial_offset=[0.01,0,0]`,
    /// `--set arms.left.links[1].mass=2`. A value that is not a TOML literal is
    /// taken as a string (`--set controller.kind=eq14`). Repeatable; applied in order.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub sets: Vec<String>,
}

impl ScenarioArgs {
    /// The scenario file (read once) and the overrides.
    pub fn source(&self) -> Result<ScenarioSource, dualarm_io::ConfigError> {
        ScenarioSource::new(self.scenario.as_deref(), &self.sets)
    }

    /// The resolved scenario.
    pub fn load(&self) -> Result<dualarm::Scenario, dualarm_io::ConfigError> {
        self.source()?.scenario()
    }
}

/// `--window T0,T1`, shared by `dualarm report`, `run` and `compare`.
#[derive(Debug, Clone, Default, Args)]
pub struct WindowArgs {
    /// Draw the time plots over T0 ≤ t ≤ T1 only (s), e.g. `--window 2.06,3`
    /// for the part after the path, which the start transient would otherwise scale.
    #[arg(long, value_name = "T0,T1")]
    pub window: Option<String>,
}

impl WindowArgs {
    /// The window, checked: two finite numbers with T0 < T1.
    pub fn parse(&self) -> Result<Option<Window>, dualarm_report::ReportError> {
        self.window.as_deref().map(Window::parse).transpose()
    }
}

pub use dualarm_io::scenario::enum_name;
