//! Scenario files: a TOML table laid over the reference scenario, then the
//! `--set KEY=VALUE` overrides, then deserialised into a [`Scenario`].
//!
//! A file may be partial: whatever it leaves out takes the reference value
//! (`Scenario::default()`, docs/model.md#the-reference-scenario). Every key the user writes is
//! checked against the reference's structure first, so an unknown key is
//! reported with its full dotted path and the nearest known key; a wrong type
//! is reported with the key and serde's expectation. Range checks are the
//! library's (`Scenario::build`).

mod expect;
mod merge;
mod unknown;

use std::path::Path;

use dualarm::Scenario;
use toml::Value;

pub use crate::path::{KeyPath, Segment};
pub use crate::reference::{reference_value, to_toml, PAPER_TOML};
pub use expect::is_internal as is_internal_message;
pub use merge::merge;
pub use unknown::edit_distance;

/// Why a scenario could not be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ConfigError {
    /// The file could not be read.
    #[error("cannot read scenario file {path}: {message}")]
    Read {
        /// The file.
        path: String,
        /// The operating system's reason.
        message: String,
    },
    /// The file is not valid TOML.
    #[error("{origin}:{line}:{column}: malformed TOML: {message}")]
    Parse {
        /// The file.
        origin: String,
        /// 1-based line of the error.
        line: usize,
        /// 1-based column of the error.
        column: usize,
        /// What the parser expected.
        message: String,
    },
    /// A key that no scenario has.
    #[error("{origin}: unknown key `{key}`{hint}")]
    UnknownKey {
        /// The file or `--set`.
        origin: String,
        /// Full dotted path.
        key: String,
        /// ", did you mean `...`?" or the known keys at that level.
        hint: String,
    },
    /// A `--set` argument that is not `KEY=VALUE` with a well-formed key.
    #[error("--set {arg}: {message}")]
    BadSet {
        /// The argument as given.
        arg: String,
        /// What is wrong.
        message: String,
    },
    /// A value of the wrong type (or an unknown name for an enumerated key).
    #[error("{origin}: `{key}` = {value}: {message}")]
    Type {
        /// The file or `--set`.
        origin: String,
        /// Full dotted path.
        key: String,
        /// The value given, as TOML.
        value: String,
        /// What was expected.
        message: String,
    },
    /// An argument of a command or a study (not a scenario key) is wrong; the
    /// message names it (`--samples 0: ...`).
    #[error("{0}")]
    Argument(String),
    /// The scenario reads but is not valid (a range check, an unreachable pose).
    #[error("invalid scenario: {0}")]
    Invalid(String),
}

/// Reads the scenario file at `path`, lays it over the reference and applies
/// each `--set KEY=VALUE` in order (see [`load`]).
pub fn load_file(path: &Path, sets: &[String]) -> Result<Scenario, ConfigError> {
    load(Some(path), sets)
}

/// A scenario from (partial) TOML text laid over the reference; `name_hint`
/// names it when the text sets no `name`. Messages call the text "scenario text".
pub fn from_toml_str(text: &str, name_hint: Option<&str>) -> Result<Scenario, ConfigError> {
    resolve(text, "scenario text", name_hint, &[])
}

/// Applies one `KEY=VALUE` (as `--set` does) to a resolved scenario; the
/// scenario is unchanged when the argument is refused.
pub fn apply_set(scenario: &mut Scenario, set: &str) -> Result<(), ConfigError> {
    let reference = reference_value();
    let mut doc = Value::try_from(&*scenario).expect("a scenario serialises to TOML");
    apply_set_to_document(&mut doc, &reference, set)?;
    *scenario = deserialize(&doc, &reference, &format!("--set {set}"))?;
    Ok(())
}

/// Reads the scenario file at `path` (the embedded reference when `None`),
/// lays it over the reference, applies each `--set KEY=VALUE` in order and
/// deserialises the result. A file that does not set `name` is named after
/// its file stem.
pub fn load(path: Option<&Path>, sets: &[String]) -> Result<Scenario, ConfigError> {
    match path {
        None => resolve(PAPER_TOML, "built-in scenarios/paper.toml", None, sets),
        Some(p) => {
            let text = read_text(p)?;
            let stem = p.file_stem().map(|s| s.to_string_lossy().into_owned());
            resolve(&text, &p.display().to_string(), stem.as_deref(), sets)
        }
    }
}

/// Largest scenario file read, in bytes (the reference is 1.4 kB): a file is
/// read only up to this, so `dualarm check /dev/zero` is an error, not a hang.
pub const MAX_FILE_BYTES: u64 = 1 << 20;

/// The text of the scenario file at `path`, refused when larger than
/// [`MAX_FILE_BYTES`] or not UTF-8.
pub fn read_text(path: &Path) -> Result<String, ConfigError> {
    use std::io::Read;
    let err = |message: String| ConfigError::Read { path: path.display().to_string(), message };
    let file = crate::read::open_regular(path, u64::MAX).map_err(|e| err(e.message))?;
    let mut bytes = Vec::new();
    file.take(MAX_FILE_BYTES + 1).read_to_end(&mut bytes).map_err(|e| err(e.to_string()))?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(err(format!("larger than {} kB, the most a scenario file may hold", MAX_FILE_BYTES / 1024)));
    }
    String::from_utf8(bytes).map_err(|e| err(format!("not UTF-8 text (byte {} is not valid)", e.utf8_error().valid_up_to())))
}

/// [`load`] on text already in memory; `origin` names it in messages,
/// `default_name` is used when the text sets no `name`.
pub fn resolve(text: &str, origin: &str, default_name: Option<&str>, sets: &[String]) -> Result<Scenario, ConfigError> {
    let mut user: toml::Table = text.parse().map_err(|e: toml::de::Error| parse_error(text, origin, &e))?;
    if let Some(name) = default_name {
        user.entry("name").or_insert_with(|| Value::String(name.to_string()));
    }
    let reference = reference_value();
    let user = Value::Table(user);
    unknown::check(&user, &reference, "", origin)?;
    let mut merged = reference.clone();
    merge(&mut merged, user);
    let mut scenario = deserialize(&merged, &reference, origin)?;
    for set in sets {
        apply_set_to_document(&mut merged, &reference, set)?;
        scenario = deserialize(&merged, &reference, &format!("--set {set}"))?;
    }
    Ok(scenario)
}

/// Applies one `KEY=VALUE` to the merged document `doc`. KEY is a dotted path
/// (`controller.rbf.w0`, `arms.left.links[1].mass`); VALUE is a TOML literal
/// (`3`, `1e-4`, `[0.01, 0, 0]`, `"x"`, `{ dt = 1e-4 }`), or, when it is not
/// one, a string (`eq14`).
pub fn apply_set_to_document(doc: &mut Value, reference: &Value, set: &str) -> Result<(), ConfigError> {
    let bad = |message: String| ConfigError::BadSet { arg: set.to_string(), message };
    let (key, raw) = set.split_once('=').ok_or_else(|| bad("expected KEY=VALUE, for example sim.dt=1e-4".into()))?;
    let path = KeyPath::parse(key.trim()).map_err(bad)?;
    let value = parse_literal(raw.trim()).map_err(bad)?;
    unknown::check_path(&path, reference, "--set")?;
    if let Value::Table(_) = value {
        // a table value: its keys are checked like a file's, relative to the path
        if let Some(r) = path.lookup(reference) {
            unknown::check(&value, r, &path.to_string(), "--set")?;
        }
    }
    // tables of optional keys that the document leaves out (`[sensors]`) are made on the way
    path.create_tables(doc);
    let slot = path.slot(doc).map_err(bad)?;
    match slot {
        Some(target) => merge(target, value),
        None => path.insert(doc, value).map_err(bad)?,
    }
    Ok(())
}

/// Checks that `key` (a dotted path) names a scenario key; `origin` names the argument in the message.
pub fn check_key(key: &str, origin: &str) -> Result<(), ConfigError> {
    let path = KeyPath::parse(key).map_err(|message| ConfigError::BadSet { arg: origin.to_string(), message })?;
    unknown::check_path(&path, &reference_value(), origin)
}

/// A `--set` value: a TOML literal when it is one, else the text as a
/// string; refused when it is written as a number TOML cannot hold (`1e999`,
/// an integer beyond 64 bits), which would otherwise be taken as a string.
pub fn parse_literal(raw: &str) -> Result<Value, String> {
    match format!("v = {raw}").parse::<toml::Table>() {
        Ok(mut t) if t.len() == 1 => Ok(t.remove("v").unwrap_or_else(|| Value::String(raw.to_string()))),
        Err(_) if looks_numeric(raw) => {
            Err(format!("`{raw}` is not a number a scenario can hold: numbers are 64-bit floats up to about 1.8e308, whole numbers up to 9223372036854775807"))
        }
        _ => Ok(Value::String(raw.to_string())),
    }
}

/// Written as a number: digits with an optional sign, point, exponent and `_`.
fn looks_numeric(raw: &str) -> bool {
    let body = raw.strip_prefix(['+', '-']).unwrap_or(raw);
    body.starts_with(|c: char| c.is_ascii_digit() || c == '.')
        && body.chars().all(|c| c.is_ascii_digit() || "._eE+-".contains(c))
        && body.chars().any(|c| c.is_ascii_digit())
}

fn parse_error(text: &str, origin: &str, e: &toml::de::Error) -> ConfigError {
    let start = e.span().map(|s| s.start).unwrap_or(0).min(text.len());
    let before = &text[..start];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map(|l| l.chars().count()).unwrap_or(0) + 1;
    let mut message = e.message().trim().to_string();
    if expect::is_internal(&message) {
        // the parser's words for a literal it cannot hold speak of Rust types
        message = if message.contains("integer") {
            "a whole number beyond 64 bits (whole numbers go up to 9223372036854775807; write a float such as 1e20)".into()
        } else {
            "a value TOML cannot hold".into()
        };
    }
    ConfigError::Parse { origin: origin.to_string(), line, column, message }
}

/// Deserialises the merged document; on failure finds the key whose value
/// is at fault by trying each changed leaf alone on the reference.
fn deserialize(merged: &Value, reference: &Value, origin: &str) -> Result<Scenario, ConfigError> {
    let whole = merged.clone().try_into::<Scenario>();
    let err = match whole {
        Ok(s) => return Ok(s),
        Err(e) => e,
    };
    let mut leaves = Vec::new();
    merge::changed_leaves(merged, reference, &mut KeyPath::default(), &mut leaves);
    for (path, value) in leaves {
        let mut trial = reference.clone();
        path.create_tables(&mut trial);
        if path.insert(&mut trial, value.clone()).is_err() {
            continue;
        }
        if let Err(e) = trial.try_into::<Scenario>() {
            return Err(type_error(origin, &path, &value, e.message(), reference));
        }
    }
    let message = err.message().trim();
    let message = if expect::is_internal(message) { "a value of the wrong type (`dualarm keys` lists every key and its default)" } else { message };
    Err(ConfigError::Invalid(message.to_string()))
}

fn type_error(origin: &str, path: &KeyPath, value: &Value, message: &str, reference: &Value) -> ConfigError {
    let message = expect::describe(path, value, message, reference);
    ConfigError::Type { origin: origin.to_string(), key: path.to_string(), value: value.to_string(), message }
}

#[cfg(test)]
mod tests;

/// A scenario enum as written in a scenario file ("paper", "rigid", "eq14").
pub fn enum_name<T: serde::Serialize>(v: &T) -> String {
    match Value::try_from(v) {
        Ok(Value::String(s)) => s,
        _ => "?".into(),
    }
}
