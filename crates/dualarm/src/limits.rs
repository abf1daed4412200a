//! Plausible ranges of a scenario's magnitudes, in one place.
//!
//! The validators next to each model (`Link::validate`, `Object::new`,
//! `Gains::new`, ...) check signs and finiteness; this table adds the
//! magnitudes a planar dual-arm experiment can have, so that an absurd value
//! (a link of 10³⁰⁰ kg, a network of 10⁷ nodes) is refused where it enters,
//! with the key and the range, rather than overflowing at t = 0 or allocating
//! gigabytes. The bounds are wide (orders of magnitude around the reference
//! scenario of docs/model.md, *The reference scenario*): widen a row here if
//! a real robot needs it. [`check_ranges`] applies every row; the scenario's
//! `name` is checked by [`check_name`].

use crate::error::ParamError;
use crate::scenario::Scenario;

/// The plausible range of one key (`[k]` stands for any link index,
/// `[i]` for any element of a fixed-length array).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    /// Dotted key, as in a scenario file.
    pub key: &'static str,
    /// Smallest plausible value.
    pub min: f64,
    /// Largest plausible value.
    pub max: f64,
    /// SI unit ("" for a pure number).
    pub unit: &'static str,
}

const fn range(key: &'static str, min: f64, max: f64, unit: &'static str) -> Range {
    Range { key, min, max, unit }
}

/// Most hidden nodes of the RBF network (`controller.rbf.nodes`): the state
/// holds 6 weights per node and each control step costs O(nodes).
pub const MAX_RBF_NODES: usize = 10_000;

/// Longest scenario `name`, in characters (it becomes part of folder names,
/// which file systems limit to 255 bytes).
pub const MAX_NAME_CHARS: usize = 100;

/// Every bounded key. Signs and finiteness are the models' own checks; a
/// finite value outside its row's `[min, max]` is refused here.
pub const RANGES: &[Range] = &[
    range("gravity", -100.0, 100.0, "m/s^2"),
    range("arms.*.base[i]", -100.0, 100.0, "m"),
    range("arms.*.links[k].length", 1e-3, 100.0, "m"),
    range("arms.*.links[k].mass", 1e-6, 1e4, "kg"),
    range("arms.*.links[k].inertia", 1e-9, 1e6, "kg m^2"),
    range("object.mass", 1e-6, 1e4, "kg"),
    range("object.width", 1e-3, 100.0, "m"),
    range("object.height", 1e-3, 100.0, "m"),
    range("object.inertia", 1e-9, 1e6, "kg m^2"),
    range("trajectory.start[i]", -100.0, 100.0, "m or rad"),
    range("trajectory.end[i]", -100.0, 100.0, "m or rad"),
    range("trajectory.duration", 1e-3, 1e6, "s"),
    range("model.deviation", -0.99, 1e3, ""),
    range("plant.sigma_min", 1e-9, 10.0, "m"),
    range("plant.friction.stiffness", 1e-3, 1e10, "N/m"),
    range("plant.friction.damping", 0.0, 1e8, "N s/m"),
    range("plant.friction.friction", 0.0, 10.0, ""),
    range("plant.friction.half_width", 1e-6, 1.0, "m"),
    range("plant.friction.tangential_stiffness", 1e-3, 1e10, "N/m"),
    range("plant.friction.tangential_damping", 0.0, 1e8, "N s/m"),
    range("plant.friction.preload", 0.0, 1e6, "N"),
    range("controller.gains.ks[i]", 0.0, 1e6, ""),
    range("controller.gains.lambda[i]", 0.0, 1e6, "1/s"),
    range("controller.gains.gamma[i]", 0.0, 1e6, "1/s"),
    range("controller.gains.gamma0[i]", 0.0, 1e6, ""),
    range("controller.rbf.nodes", 1.0, MAX_RBF_NODES as f64, ""),
    range("controller.rbf.centre_min", -1e6, 1e6, ""),
    range("controller.rbf.centre_max", -1e6, 1e6, ""),
    range("controller.rbf.width", 0.0, 1e6, ""),
    range("controller.rbf.rate", 0.0, 1e6, ""),
    range("controller.rbf.w0", -1e6, 1e6, ""),
    range("controller.squeeze", 0.0, 1e6, "N"),
];

/// The row of `key` (in the table's form, `arms.*.links[k].mass`).
pub fn range_of(key: &str) -> Option<&'static Range> {
    RANGES.iter().find(|r| r.key == key)
}

/// Checks one value against the row `key`; `field` is the path named in the
/// error (`arms.left.links[1].mass`). Non-finite values pass: the model's own
/// check reports them.
/// `100`, `0.001`, `1e-6`, `1e4`: the shorter of the plain and the exponent form.
fn short(v: f64) -> String {
    let (plain, exp) = (format!("{v}"), format!("{v:e}"));
    if plain.len() <= exp.len() {
        plain
    } else {
        exp
    }
}

fn within(field: &str, key: &str, value: f64) -> Result<(), ParamError> {
    let r = range_of(key).unwrap_or_else(|| panic!("limits::RANGES has no row {key}"));
    if value.is_finite() && !(r.min..=r.max).contains(&value) {
        let unit = if r.unit.is_empty() { String::new() } else { format!(" {}", r.unit) };
        return Err(ParamError::new(field, short(value), format!("a value in [{}, {}]{unit} (the plausible range of {})", short(r.min), short(r.max), r.key)));
    }
    Ok(())
}

/// Every bounded number of `s`: `(field, row key, value)`, the field as a
/// user writes it (`arms.left.links[1].mass`).
pub fn bounded_fields(s: &Scenario) -> Vec<(String, &'static str, f64)> {
    let mut out: Vec<(String, &'static str, f64)> = Vec::new();
    let mut each = |field: &str, key: &'static str, values: &[f64]| {
        for (i, v) in values.iter().enumerate() {
            out.push((format!("{field}[{i}]"), key, *v));
        }
    };
    for (side, arm) in [("left", &s.arms.left), ("right", &s.arms.right)] {
        each(&format!("arms.{side}.base"), "arms.*.base[i]", &arm.base);
    }
    each("trajectory.start", "trajectory.start[i]", &s.trajectory.start);
    each("trajectory.end", "trajectory.end[i]", &s.trajectory.end);
    let g = &s.controller.gains;
    each("controller.gains.ks", "controller.gains.ks[i]", &g.ks);
    each("controller.gains.lambda", "controller.gains.lambda[i]", &g.lambda);
    each("controller.gains.gamma", "controller.gains.gamma[i]", &g.gamma);
    each("controller.gains.gamma0", "controller.gains.gamma0[i]", &g.gamma0);
    let mut one = |key: &'static str, v: f64| out.push((key.to_string(), key, v));
    one("gravity", s.gravity);
    let o = &s.object;
    one("object.mass", o.mass);
    one("object.width", o.width);
    one("object.height", o.height);
    if let Some(j) = o.inertia {
        one("object.inertia", j);
    }
    one("trajectory.duration", s.trajectory.duration);
    one("model.deviation", s.model.deviation);
    one("plant.sigma_min", s.plant.sigma_min);
    let p = &s.plant.friction;
    one("plant.friction.stiffness", p.stiffness);
    one("plant.friction.damping", p.damping);
    one("plant.friction.friction", p.friction);
    one("plant.friction.half_width", p.half_width);
    one("plant.friction.tangential_stiffness", p.tangential_stiffness);
    one("plant.friction.tangential_damping", p.tangential_damping);
    one("plant.friction.preload", p.preload);
    let r = &s.controller.rbf;
    one("controller.rbf.nodes", r.nodes as f64);
    one("controller.rbf.centre_min", r.centre_min);
    one("controller.rbf.centre_max", r.centre_max);
    one("controller.rbf.width", r.width);
    one("controller.rbf.rate", r.rate);
    one("controller.rbf.w0", r.w0);
    if let crate::control::squeeze::Squeeze::Constant(f) = s.controller.squeeze {
        one("controller.squeeze", f);
    }
    for (side, arm) in [("left", &s.arms.left), ("right", &s.arms.right)] {
        for (k, link) in arm.links.iter().enumerate() {
            let at = |q: &str| format!("arms.{side}.links[{k}].{q}");
            out.push((at("length"), "arms.*.links[k].length", link.length));
            out.push((at("mass"), "arms.*.links[k].mass", link.mass));
            out.push((at("inertia"), "arms.*.links[k].inertia", link.inertia));
        }
    }
    out
}

/// Checks every bounded key of `s` against [`RANGES`] (and its `name`).
pub fn check_ranges(s: &Scenario) -> Result<(), ParamError> {
    check_name(&s.name)?;
    let nodes = s.controller.rbf.nodes;
    if nodes > MAX_RBF_NODES {
        // checked as an integer too: a usize above 2^53 is not exact as f64
        return Err(ParamError::new(
            "controller.rbf.nodes",
            nodes,
            format!("a whole number in [1, {MAX_RBF_NODES}] (the plausible range of controller.rbf.nodes)"),
        ));
    }
    bounded_fields(s).iter().try_for_each(|(field, key, v)| within(field, key, *v))
}

/// The bounded values of `s` farthest (by orders of magnitude) from the
/// reference scenario's, at most `n`, as `field = value (reference r)`: the
/// suspects when the model overflows at t = 0.
pub fn farthest_from_reference(s: &Scenario, n: usize) -> Vec<String> {
    let reference = bounded_fields(&Scenario::default());
    let mut far: Vec<(f64, String)> = bounded_fields(s)
        .into_iter()
        .filter_map(|(field, _, v)| {
            let r = reference.iter().find(|(f, _, _)| *f == field).map(|x| x.2)?;
            let decades = |x: f64| x.abs().max(1e-300).log10();
            let d = if v.is_finite() { (decades(v) - decades(r)).abs() } else { f64::INFINITY };
            (v != r).then(|| (d, format!("{field} = {} (reference {})", short(v), short(r))))
        })
        .collect();
    far.sort_by(|a, b| b.0.total_cmp(&a.0));
    far.into_iter().take(n).map(|(_, t)| t).collect()
}

/// Checks a scenario's `name`: 1 to [`MAX_NAME_CHARS`] characters, no
/// control character and no path separator (`/`, `\`), not `.` nor `..`.
/// Output folders are named after it.
pub fn check_name(name: &str) -> Result<(), ParamError> {
    let shown = || {
        let head: String = name.chars().take(40).collect();
        if head.len() < name.len() {
            format!("{head:?}... ({} characters)", name.chars().count())
        } else {
            format!("{name:?}")
        }
    };
    let n = name.chars().count();
    let expected = format!("1 to {MAX_NAME_CHARS} characters without control characters, `/` or `\\` (output folders are named after it)");
    if n == 0 || n > MAX_NAME_CHARS || name.chars().any(|c| c.is_control() || c == '/' || c == '\\') || name == "." || name == ".." {
        return Err(ParamError::new("name", shown(), expected));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_reference_scenario_is_inside_every_range() {
        check_ranges(&Scenario::default()).unwrap();
    }

    #[test]
    fn every_row_is_applied_and_rows_are_unique() {
        let mut s = Scenario::default();
        s.object.inertia = Some(0.05);
        s.controller.squeeze = crate::control::squeeze::Squeeze::Constant(5.0);
        let applied: Vec<&str> = bounded_fields(&s).iter().map(|(_, k, _)| *k).collect();
        for (i, r) in RANGES.iter().enumerate() {
            assert!(r.min < r.max, "{}", r.key);
            assert!(RANGES[i + 1..].iter().all(|o| o.key != r.key), "duplicate row {}", r.key);
            assert!(applied.contains(&r.key), "row {} is never checked", r.key);
        }
    }

    #[test]
    fn absurd_magnitudes_name_the_key_and_the_range() {
        let mut s = Scenario::default();
        s.arms.left.links[1].mass = 1e300;
        let e = check_ranges(&s).unwrap_err();
        assert_eq!(e.field, "arms.left.links[1].mass");
        assert!(e.expected.contains("1e4") && e.expected.contains("kg"), "{e}");
        let mut s = Scenario::default();
        s.controller.rbf.nodes = 10_000_000;
        assert_eq!(check_ranges(&s).unwrap_err().field, "controller.rbf.nodes");
        s.controller.rbf.nodes = MAX_RBF_NODES;
        check_ranges(&s).unwrap();
    }

    #[test]
    fn the_suspects_of_an_overflow_are_the_values_farthest_from_the_reference() {
        let mut s = Scenario::default();
        s.object.mass = 2.0;
        s.arms.right.links[2].inertia = 1e5;
        s.gravity = 9.81;
        let far = farthest_from_reference(&s, 2);
        assert_eq!(far.len(), 2);
        assert!(far[0].starts_with("arms.right.links[2].inertia = 1e5 (reference"), "{far:?}");
        assert!(far[1].starts_with("object.mass = 2 (reference 1)"), "{far:?}");
        assert!(farthest_from_reference(&Scenario::default(), 3).is_empty());
    }

    #[test]
    fn names_that_cannot_become_folders_are_refused() {
        for bad in ["", ".", "..", "a/b", "a\\b", "line\nbreak"] {
            assert!(check_name(bad).is_err(), "{bad:?}");
        }
        let long = "a".repeat(MAX_NAME_CHARS + 1);
        let e = check_name(&long).unwrap_err();
        assert!(e.value.contains("101 characters") && e.value.len() < 80, "{e}");
        check_name(&"é".repeat(MAX_NAME_CHARS)).unwrap();
        check_name("heavy object, run 2").unwrap();
    }
}
