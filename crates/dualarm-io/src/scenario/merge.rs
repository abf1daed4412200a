//! Laying a user's (partial) TOML over the reference: tables merge key by
//! key, arrays of tables element by element (so `[[arms.left.links]]` entries
//! may leave keys out), anything else is replaced.

use toml::Value;

use crate::path::{KeyPath, Segment};

fn is_table_array(a: &[Value]) -> bool {
    !a.is_empty() && a.iter().all(|v| v.is_table())
}

/// Merges `over` into `base`.
pub fn merge(base: &mut Value, over: Value) {
    match (base, over) {
        (Value::Table(b), Value::Table(o)) => {
            for (k, v) in o {
                match b.get_mut(&k) {
                    Some(bv) => merge(bv, v),
                    None => {
                        b.insert(k, v);
                    }
                }
            }
        }
        (Value::Array(b), Value::Array(o)) if is_table_array(b) && is_table_array(&o) => {
            let old = std::mem::take(b);
            for (i, v) in o.into_iter().enumerate() {
                let mut element = old.get(i).cloned().unwrap_or_else(|| Value::Table(Default::default()));
                merge(&mut element, v);
                b.push(element);
            }
        }
        (b, o) => *b = o,
    }
}

/// Every leaf of `doc` that differs from `reference` (or is absent there),
/// with its path; tables and arrays of tables of equal length are descended.
pub fn changed_leaves(doc: &Value, reference: &Value, path: &mut KeyPath, out: &mut Vec<(KeyPath, Value)>) {
    match (doc, reference) {
        (Value::Table(d), Value::Table(r)) => {
            for (k, v) in d {
                path.0.push(Segment::Key(k.clone()));
                match r.get(k) {
                    Some(rv) => changed_leaves(v, rv, path, out),
                    // a table of optional keys the reference leaves out (`[sensors]`): its leaves, one by one
                    None if v.is_table() && crate::keys::is_optional_table(&path.pattern()) => changed_leaves(v, &Value::Table(Default::default()), path, out),
                    None => out.push((path.clone(), v.clone())),
                }
                path.0.pop();
            }
        }
        (Value::Array(d), Value::Array(r)) if d.len() == r.len() && is_table_array(d) && is_table_array(r) => {
            for (i, (v, rv)) in d.iter().zip(r).enumerate() {
                path.0.push(Segment::Index(i));
                changed_leaves(v, rv, path, out);
                path.0.pop();
            }
        }
        (d, r) if d == r => {}
        (d, _) => out.push((path.clone(), d.clone())),
    }
}
