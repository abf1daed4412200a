//! Where a study's scenario comes from: a scenario file (read once, its text
//! kept: a sweep records it and resolves every run from it) or the built-in
//! reference, and the `--set` overrides laid over it, in order.

use std::path::{Path, PathBuf};

use dualarm::Scenario;
use dualarm_io::ConfigError;

/// A scenario file, scenario text, or the reference; and overrides.
#[derive(Debug, Clone, PartialEq)]
pub struct ScenarioSource {
    /// The file, None for scenario text or the built-in `scenarios/paper.toml`.
    pub path: Option<PathBuf>,
    /// The file's text, or the scenario text (both empty: the built-in scenario).
    pub text: String,
    /// `KEY=VALUE` overrides, applied in order.
    pub sets: Vec<String>,
}

impl ScenarioSource {
    /// The built-in reference scenario with `sets`.
    pub fn builtin(sets: &[String]) -> Self {
        Self { path: None, text: String::new(), sets: sets.to_vec() }
    }

    /// The scenario file `path` (read now, at most 1 MiB) with `sets`; None: the built-in one.
    pub fn new(path: Option<&Path>, sets: &[String]) -> Result<Self, ConfigError> {
        match path {
            None => Ok(Self::builtin(sets)),
            Some(p) => Ok(Self { path: Some(p.to_path_buf()), text: dualarm_io::scenario::read_text(p)?, sets: sets.to_vec() }),
        }
    }

    /// Scenario text (a whole or partial scenario, as a file would hold) with `sets`.
    pub fn from_text(text: &str, sets: &[String]) -> Self {
        Self { path: None, text: text.to_string(), sets: sets.to_vec() }
    }

    /// Whether this is the built-in scenario.
    pub fn is_builtin(&self) -> bool {
        self.path.is_none() && self.text.is_empty()
    }

    /// The text a scenario is resolved from (the reference's for the built-in one).
    pub fn text(&self) -> &str {
        if self.is_builtin() {
            dualarm_io::scenario::PAPER_TOML
        } else {
            &self.text
        }
    }

    /// Where the text came from, for messages.
    pub fn origin(&self) -> String {
        match &self.path {
            Some(p) => p.display().to_string(),
            None if self.text.is_empty() => "built-in scenarios/paper.toml".into(),
            None => "scenario text".into(),
        }
    }

    /// The file's stem: the scenario's name when its text gives none.
    pub fn stem(&self) -> Option<String> {
        self.path.as_deref().and_then(Path::file_stem).map(|s| s.to_string_lossy().into_owned())
    }

    /// The scenario, with `extra` overrides after the source's own.
    pub fn resolve(&self, extra: &[String]) -> Result<Scenario, ConfigError> {
        let sets: Vec<String> = self.sets.iter().chain(extra).cloned().collect();
        dualarm_io::scenario::resolve(self.text(), &self.origin(), self.stem().as_deref(), &sets)
    }

    /// The scenario with the source's overrides.
    pub fn scenario(&self) -> Result<Scenario, ConfigError> {
        self.resolve(&[])
    }
}
