//! What a key expects, in words: type errors are described from the
//! reference scenario's own structure (a number, a whole number, an array of
//! 3 numbers, a table with keys ..., one of the names ...), never with the
//! Rust types behind it ("expected struct SimSpec", "unit variant", "f64").
//! The names of an enumerated key are found by asking the deserialiser about a
//! name no key has, so a new variant needs no edit here.

use dualarm::Scenario;
use toml::Value;

use super::KeyPath;

/// Words of serde messages that name Rust types rather than scenario values.
const INTERNAL: [&str; 15] = [
    "struct ",
    "unit variant",
    "unknown variant",
    "newtype variant",
    "tuple variant",
    "usize",
    "u64",
    "i64",
    "u32",
    "f64",
    "sequence",
    " a map",
    "enum ",
    "invalid type",
    "Option",
];

/// Whether a deserialiser's message speaks of Rust types.
pub fn is_internal(message: &str) -> bool {
    INTERNAL.iter().any(|w| message.contains(w))
}

/// The message for `value` at `path`, refused by the deserialiser with
/// `message`: kept when it speaks of the value (a custom check's own words),
/// else what the reference holds there, in words.
pub fn describe(path: &KeyPath, value: &Value, message: &str, reference: &Value) -> String {
    let message = message.trim();
    let Some(expected) = expected(path, reference) else {
        // an optional key the reference leaves out (controller.object_law): its names all the same
        if let (Value::String(_), Some(names)) = (value, names_of(path, reference)) {
            return format!("unknown value; expected one of: {names}");
        }
        return if is_internal(message) { "a value of another type is expected here (`dualarm keys` lists every key)".into() } else { message.into() };
    };
    if let (Value::String(_), Expected::Names(names)) = (value, &expected) {
        return format!("unknown value; expected one of: {names}");
    }
    if !is_internal(message) && !message.contains("invalid length") {
        return message.into();
    }
    format!("expected {}", expected.words())
}

enum Expected {
    /// The names of an enumerated key (and what else it takes), as the deserialiser lists them.
    Names(String),
    /// Anything else, in words.
    Words(String),
}

impl Expected {
    fn words(&self) -> String {
        match self {
            Expected::Names(n) => format!("one of: {n}"),
            Expected::Words(w) => w.clone(),
        }
    }
}

/// What the reference holds at `path` (an index past the reference's length
/// is read as its first element), in words.
fn expected(path: &KeyPath, reference: &Value) -> Option<Expected> {
    let pattern = path.pattern();
    let Some(at) = lookup_any_index(path, reference) else {
        // a key the reference leaves out: a table of optional keys, or an optional key
        if crate::keys::is_optional_table(&pattern) {
            return Some(table_words(path, reference));
        }
        if crate::keys::is_optional(&pattern) {
            return names_of(path, reference).map(Expected::Names);
        }
        return None;
    };
    Some(match at {
        Value::String(_) => match names_of(path, reference) {
            Some(names) => Expected::Names(names),
            None => Expected::Words("a string in quotes".into()),
        },
        Value::Float(_) => Expected::Words("a number".into()),
        Value::Integer(_) => Expected::Words("a whole number >= 0".into()),
        Value::Boolean(_) => Expected::Words("true or false".into()),
        Value::Datetime(_) => Expected::Words("a date".into()),
        Value::Array(a) if a.iter().all(Value::is_table) && !a.is_empty() => {
            Expected::Words(format!("an array of tables (`[[{path}]]` sections, {} in the reference)", a.len()))
        }
        Value::Array(a) => Expected::Words(format!("an array of {} numbers, e.g. {}", a.len(), Value::Array(a.clone()))),
        Value::Table(_) => table_words(path, reference),
    })
}

/// "a table ...; set one of its keys: ..." with every key the table may hold:
/// the reference's and the optional ones (the key registry's).
fn table_words(path: &KeyPath, reference: &Value) -> Expected {
    let pattern = path.pattern();
    let mut keys: Vec<String> = match lookup_any_index(path, reference) {
        Some(Value::Table(t)) => t.keys().map(|k| format!("{path}.{k}")).collect(),
        _ => Vec::new(),
    };
    for row in crate::keys::KEYS {
        if let Some(rest) = row.path.strip_prefix(&format!("{pattern}.")) {
            let child = rest.split(['.', '[']).next().unwrap_or(rest);
            let key = format!("{path}.{child}");
            if !keys.contains(&key) {
                keys.push(key);
            }
        }
    }
    Expected::Words(format!("a table, not a single value; set one of its keys: {}", keys.join(", ")))
}

fn lookup_any_index<'a>(path: &KeyPath, reference: &'a Value) -> Option<&'a Value> {
    let mut v = reference;
    for s in &path.0 {
        v = match (s, v) {
            (super::Segment::Key(k), Value::Table(t)) => t.get(k)?,
            (super::Segment::Index(i), Value::Array(a)) => a.get(*i).or(a.first())?,
            _ => return None,
        };
    }
    Some(v)
}

/// The names a string key accepts, when it is enumerated: the reference with
/// a name no key has at `path`, and the deserialiser's list of what it expected.
fn names_of(path: &KeyPath, reference: &Value) -> Option<String> {
    let mut trial = reference.clone();
    let probe = "\u{1}";
    path.create_tables(&mut trial);
    path.insert(&mut trial, Value::String(probe.into())).ok()?;
    let message = trial.try_into::<Scenario>().err()?.message().trim().to_string();
    let list = message.rsplit_once("expected ").map(|(_, l)| l)?;
    // an enumeration lists its names quoted; a number or a free string names its Rust type (`u64`)
    if !list.contains('`') && !list.contains('"') {
        return None;
    }
    let list = list.strip_prefix("one of ").unwrap_or(list);
    // serde lists two names as "`a` or `b`", more as "`a`, `b`, `c`"
    Some(list.replace("` or `", "`, `").replace('`', ""))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::reference_value;

    fn words(key: &str, value: Value, message: &str) -> String {
        describe(&KeyPath::parse(key).unwrap(), &value, message, &reference_value())
    }

    #[test]
    fn enumerated_keys_list_their_names() {
        let m = words("arms.left.elbow", Value::Integer(1), "invalid type: unit variant, expected string only");
        assert_eq!(m, "expected one of: positive, negative");
        let m = words("controller.kind", Value::String("pid".into()), "unknown variant `pid`, expected one of ...");
        assert_eq!(m, "unknown value; expected one of: paper, paper-no-nn, eq14, computed-torque, passive");
        let m = words("sim.seed", Value::Float(-0.0), "invalid type: floating point `-0`, expected u64");
        assert!(!m.contains("u64"), "{m}");
        let m = words("controller.squeeze", Value::Boolean(true), "invalid type: boolean `true`, expected ...");
        assert!(m.contains("\"auto-forces\"") && m.contains("internal force"), "{m}");
        // optional keys the reference leaves out name their values too
        let m = words("controller.object_law", Value::String("ls".into()), "unknown variant `ls`, expected one of ...");
        assert_eq!(m, "unknown value; expected one of: paper, composite, memory, drem");
        let m = words("controller.identification.arms", Value::String("links".into()), "unknown variant `links`, expected one of ...");
        assert_eq!(m, "unknown value; expected one of: nominal, scale, proximal, all");
    }

    #[test]
    fn tables_numbers_and_arrays_are_described_from_the_reference() {
        let m = words("sim", Value::Integer(1), "invalid type: integer `1`, expected struct SimSpec");
        assert!(m.contains("a table") && m.contains("sim.duration") && !m.contains("SimSpec"), "{m}");
        let m = words("plant.friction", Value::Integer(5), "invalid type: integer `5`, expected struct PadLaw");
        assert!(m.contains("plant.friction.stiffness") && !m.contains("PadLaw"), "{m}");
        assert_eq!(words("object.mass", Value::String("fast".into()), "invalid type: string \"fast\", expected f64"), "expected a number");
        assert_eq!(words("controller.rbf.nodes", Value::Integer(-5), "invalid value: integer `-5`, expected usize"), "expected a whole number >= 0");
        let m = words("sim.initial_offset", Value::Array(vec![]), "invalid length 0, expected an array of length 3");
        assert!(m.starts_with("expected an array of 3 numbers"), "{m}");
        assert_eq!(words("name", Value::Integer(3), "invalid type: integer `3`, expected a string"), "expected a string in quotes");
    }
}
