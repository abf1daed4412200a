//! Unknown keys: every key a user writes is looked up in the reference
//! scenario's structure (plus the optional keys the reference leaves out,
//! such as `object.inertia`); one that is not there is reported with its full
//! dotted path and the nearest known key.

use toml::Value;

use super::ConfigError;
use crate::path::{KeyPath, Segment};

/// Checks every key of `user` (found at `at` in the document) against `reference`.
pub fn check(user: &Value, reference: &Value, at: &str, origin: &str) -> Result<(), ConfigError> {
    let start = if at.is_empty() { KeyPath::default() } else { KeyPath::parse(at).unwrap_or_default() };
    let mut found = Vec::new();
    walk(user, reference, &start, &mut found);
    match found.into_iter().next() {
        None => Ok(()),
        Some((path, siblings)) => Err(unknown(origin, &path, &siblings)),
    }
}

/// Checks that a `--set` path names a key of the scenario.
pub fn check_path(path: &KeyPath, reference: &Value, origin: &str) -> Result<(), ConfigError> {
    let mut v = reference;
    let mut here = KeyPath::default();
    for s in &path.0 {
        here = here.child(s.clone());
        v = match (s, v) {
            (Segment::Key(k), Value::Table(t)) => match t.get(k) {
                Some(x) => x,
                None if crate::keys::is_optional(&path.pattern()) => return Ok(()),
                None if crate::keys::is_optional(&here.pattern()) => return Ok(()),
                // the table itself (`--set sensors=...`): its value's type is checked by deserialisation
                None if crate::keys::is_optional_table(&here.pattern()) && here == *path => return Ok(()),
                None if crate::keys::is_optional_table(&here.pattern()) => {
                    let mut rest = here.clone();
                    for s2 in &path.0[here.0.len()..] {
                        rest = rest.child(s2.clone());
                        if !crate::keys::is_optional(&rest.pattern()) && !crate::keys::is_optional_table(&rest.pattern()) {
                            return Err(unknown(origin, &rest, &known_keys(&toml::Table::new(), &rest)));
                        }
                    }
                    return Ok(());
                }
                None => return Err(unknown(origin, &here, &known_keys(t, &here))),
            },
            // an index beyond the reference's length is checked against its first element
            (Segment::Index(i), Value::Array(a)) => match a.get(*i).or(a.first()) {
                Some(x) => x,
                None => return Ok(()),
            },
            (Segment::Index(_), _) => return Err(unknown(origin, &here, &[])),
            (Segment::Key(_), _) => return Err(unknown(origin, &here, &[])),
        };
    }
    Ok(())
}

fn known_keys(table: &toml::Table, path: &KeyPath) -> Vec<String> {
    let parent = KeyPath(path.0[..path.0.len() - 1].to_vec()).pattern();
    let mut keys: Vec<String> = table.keys().cloned().collect();
    for row in crate::keys::KEYS.iter().filter(|r| r.optional) {
        if let Some((p, k)) = row.path.rsplit_once('.') {
            if p == parent {
                keys.push(k.to_string());
            }
        }
    }
    keys
}

/// Checks a table the reference leaves out (`[sensors]`) against the optional keys under it.
fn walk_optional(user: &Value, path: &KeyPath, found: &mut Vec<(KeyPath, Vec<String>)>) {
    let Value::Table(u) = user else { return };
    for (k, v) in u {
        let here = path.child(Segment::Key(k.clone()));
        let p = here.pattern();
        if crate::keys::is_optional_table(&p) {
            walk_optional(v, &here, found);
        } else if !crate::keys::is_optional(&p) {
            found.push((here.clone(), known_keys(&toml::Table::new(), &here)));
        }
    }
}

fn walk(user: &Value, reference: &Value, path: &KeyPath, found: &mut Vec<(KeyPath, Vec<String>)>) {
    match (user, reference) {
        (Value::Table(u), Value::Table(r)) => {
            for (k, v) in u {
                let here = path.child(Segment::Key(k.clone()));
                match r.get(k) {
                    Some(rv) => walk(v, rv, &here, found),
                    None if crate::keys::is_optional(&here.pattern()) => {}
                    None if crate::keys::is_optional_table(&here.pattern()) => walk_optional(v, &here, found),
                    None => found.push((here.clone(), known_keys(r, &here))),
                }
            }
        }
        (Value::Array(u), Value::Array(r)) => {
            for (i, v) in u.iter().enumerate() {
                if let Some(rv) = r.get(i).or(r.first()) {
                    walk(v, rv, &path.child(Segment::Index(i)), found);
                }
            }
        }
        // a wrong type is reported by deserialisation, with the key
        _ => {}
    }
}

fn unknown(origin: &str, path: &KeyPath, siblings: &[String]) -> ConfigError {
    let key = path.to_string();
    let name = match path.0.last() {
        Some(Segment::Key(k)) => k.clone(),
        _ => key.clone(),
    };
    let parent = KeyPath(path.0[..path.0.len().saturating_sub(1)].to_vec());
    let prefix = if parent.0.is_empty() { String::new() } else { format!("{parent}.") };
    // a near name among its siblings; else, inside a known table, the siblings
    // themselves (a near name in another table is a guess: `trajectory.speed`
    // is not `sim.seed`); at the top level a near key anywhere
    let listed = || format!("; known keys here: {}", siblings.iter().map(|s| format!("{prefix}{s}")).collect::<Vec<_>>().join(", "));
    let hint = match (nearest(&name, siblings.iter().map(String::as_str)), parent.0.is_empty()) {
        (Some(best), _) => format!("; did you mean `{prefix}{best}`?"),
        (None, false) if !siblings.is_empty() => listed(),
        (None, _) => match nearest_anywhere(&name) {
            Some(best) => format!("; did you mean `{best}`?"),
            None if siblings.is_empty() => String::new(),
            None => listed(),
        },
    };
    ConfigError::UnknownKey { origin: origin.to_string(), key, hint }
}

/// The candidate closest to `name` by edit distance, if close enough to be a typo.
fn nearest<'a>(name: &str, candidates: impl Iterator<Item = &'a str>) -> Option<&'a str> {
    let limit = (name.chars().count() / 3).max(1);
    candidates.map(|c| (edit_distance(name, c), c)).filter(|(d, _)| *d <= limit).min_by_key(|(d, _)| *d).map(|(_, c)| c)
}

/// A key of the key table, anywhere, whose last segment is close to `name`
/// (`dt` at the top level: `sim.dt`).
fn nearest_anywhere(name: &str) -> Option<String> {
    let rows = crate::keys::KEYS.iter().map(|r| r.path);
    let last = |p: &'static str| p.rsplit('.').next().unwrap_or(p);
    let best = nearest(name, rows.clone().map(last))?;
    rows.into_iter().find(|p| last(p) == best).map(|p| p.replace("[k]", "[0]"))
}

/// Levenshtein distance.
pub fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != *cb)).min(row[j] + 1).min(row[j + 1] + 1);
            prev = cur;
        }
    }
    row[b.len()]
}
