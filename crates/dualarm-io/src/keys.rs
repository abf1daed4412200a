//! Every scenario key: its unit and a one-line meaning (`dualarm keys`
//! prints [`table`]). The
//! default values are not copied here: they are read from the reference
//! scenario itself, so they cannot go stale. A test checks that every key of
//! the reference's serialisation has a row, and every row a key.

use toml::Value;

use crate::path::{KeyPath, Segment};
use crate::reference::reference_value;

/// One row of the key table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Key {
    /// Dotted path; `[k]` stands for any index of an array of tables.
    pub path: &'static str,
    /// SI unit ("" for a pure number, printed "1"; "-" for text).
    pub unit: &'static str,
    /// What it means, in one line.
    pub meaning: &'static str,
    /// True for a key the reference leaves out (it has a computed default).
    pub optional: bool,
}

const fn key(path: &'static str, unit: &'static str, meaning: &'static str) -> Key {
    Key { path, unit, meaning, optional: false }
}

/// The key table, in file order.
pub const KEYS: &[Key] = &[
    key("name", "-", "short name of the scenario, used for output folders"),
    key("gravity", "m/s^2", "g, along -Y"),
    key("arms.left.base", "m", "arm 1 (left face): position of joint 1"),
    key("arms.left.elbow", "-", "arm 1 inverse-kinematics branch: sign of q_2, \"negative\" or \"positive\""),
    key("arms.left.links[k].length", "m", "arm 1 link k: length l, joint to joint"),
    key("arms.left.links[k].mass", "kg", "arm 1 link k: mass m"),
    key("arms.left.links[k].com", "m", "arm 1 link k: centre of mass r from the proximal joint, in [0, l]"),
    key("arms.left.links[k].inertia", "kg m^2", "arm 1 link k: moment of inertia I about its centre of mass"),
    key("arms.right.base", "m", "arm 2 (right face): position of joint 1"),
    key("arms.right.elbow", "-", "arm 2 inverse-kinematics branch: sign of q_2, \"negative\" or \"positive\""),
    key("arms.right.links[k].length", "m", "arm 2 link k: length l, joint to joint"),
    key("arms.right.links[k].mass", "kg", "arm 2 link k: mass m"),
    key("arms.right.links[k].com", "m", "arm 2 link k: centre of mass r from the proximal joint, in [0, l]"),
    key("arms.right.links[k].inertia", "kg m^2", "arm 2 link k: moment of inertia I about its centre of mass"),
    key("object.mass", "kg", "M, the object's mass"),
    key("object.width", "m", "L, face-to-face width between the contacts"),
    key("object.height", "m", "h, the object's height"),
    Key { path: "object.inertia", unit: "kg m^2", meaning: "J about the centre; omitted: the rectangle's M (L^2 + h^2) / 12", optional: true },
    key("grasp.offsets", "m", "Y_1, Y_2: contact offsets along the object's n axis, |Y| <= h/2"),
    key("grasp.tip_angles", "rad", "alpha_1, alpha_2: tip angle relative to the object"),
    key("trajectory.start", "m, m, rad", "z0 = (x, y, theta), start of the rest-to-rest quintic"),
    key("trajectory.end", "m, m, rad", "zf = (x, y, theta), end of the quintic, held after T"),
    key("trajectory.duration", "s", "T, duration of the quintic"),
    opt("trajectory.excitation.duration", "s", "T_e of an identification motion before the quintic (which then starts at T_e; lengthen sim.duration); any excitation key turns it on; default 1"),
    opt("trajectory.excitation.amplitude", "m, m, rad", "identification motion: a_i sin^2(pi t/T_e) sin(2 pi n_i t/T_e) about trajectory.start, per axis; default [0.01, 0.01, 0.2]"),
    opt("trajectory.excitation.cycles", "", "identification motion: n_i >= 1, whole cycles per axis over T_e; default [1, 2, 2]"),
    key("model.deviation", "", "controller's masses and inertias = plant's / (1 + deviation); > -1"),
    key("plant.kind", "-", "\"rigid\" (tips welded to the object) or \"friction\" (finger pads, compliant contact, Coulomb friction)"),
    key("plant.sigma_min", "m", "a pose with sigma_min(J_i) below this ends the run"),
    key("plant.friction.stiffness", "N/m", "friction plant: k_n, normal stiffness of one pad contact point"),
    key("plant.friction.damping", "N s/m", "friction plant: c_n, normal damping of one pad contact point"),
    key("plant.friction.friction", "", "friction plant: mu, Coulomb friction coefficient (static = kinetic)"),
    key("plant.friction.half_width", "m", "friction plant: half-width of a pad (its two contact points at +-w from the tip)"),
    key("plant.friction.tangential_stiffness", "N/m", "friction plant: k_t, bristle stiffness of one contact point"),
    key("plant.friction.tangential_damping", "N s/m", "friction plant: c_t, bristle damping of one contact point"),
    key("plant.friction.preload", "N", "friction plant: normal force of each pad at t = 0"),
    key("controller.kind", "-", "paper, paper-no-nn, eq14, computed-torque or passive"),
    key("controller.variant", "-", "f0's model: \"paper\" (eq. 8 as printed) or \"split\" (arms only)"),
    key("controller.gains.ks", "", "K_s, diagonal of the 6x6 joint-space gain"),
    key("controller.gains.lambda", "1/s", "Lambda, diagonal of the 3x3 sliding-surface gain (s = e' + Lambda e)"),
    key("controller.gains.gamma", "1/s", "gamma, diagonal of the 3x3 gain of the object-model residual"),
    key("controller.gains.gamma0", "", "Gamma_0, diagonal of the 2x2 adaptation gain of (M^, J^), eq. 17"),
    key("controller.rbf.nodes", "", "m, hidden nodes of the RBF network (eqs. 20-22)"),
    key("controller.rbf.centre_min", "", "first centre c_j along the diagonal"),
    key("controller.rbf.centre_max", "", "last centre c_j along the diagonal"),
    key("controller.rbf.width", "", "b, the Gaussian width"),
    key("controller.rbf.rate", "", "Gamma, the learning rate of dW^/dt = Gamma h xi^T"),
    key("controller.rbf.w0", "", "every entry of W^(0)"),
    key("controller.squeeze", "N", "internal force along E's null space: \"off\" (the paper), a constant f_int in N, \"auto\" (keeps each pad inside its friction and moment limits along N), \"optimal\" (the least-squeeze internal wrench, 3 components, inside both pads' wrench cones) or \"auto-forces\" (friction cones of the moment-free E⁺F_z^d only)"),
    Key {
        path: "controller.min_normal_force",
        unit: "N",
        meaning: "\"optimal\" squeeze: the least normal force kept on each pad; omitted: 10",
        optional: true,
    },
    Key {
        path: "controller.max_normal_force",
        unit: "N",
        meaning: "\"optimal\" squeeze: the largest normal force asked of each pad (beyond it the step is flagged infeasible); omitted: no bound",
        optional: true,
    },
    key("controller.friction_margin", "", "m in [0, 1): the auto squeezes keep |lambda_i| <= (1 - m) mu f_i (\"auto\": and |mu_i| <= (1 - m) w f_i)"),
    opt("sim.dt", "s", "fixed RK4 step of the plant; omitted: chosen (1e-3 on the rigid grasp; on the pads PadPlant::suggested_step; with controller.rate a divisor of the period)"),
    key("sim.duration", "s", "simulated time"),
    key("sim.initial_offset", "m, m, rad", "the plant starts at z_d(0) + this offset, at rest"),
    Key { path: "sim.record_every", unit: "", meaning: "record every k-th step in timeseries.csv (and the last, t = duration); omitted: every step", optional: true },
    Key {
        path: "sim.integrator",
        unit: "-",
        meaning: "\"rk4\" (explicit, the default), \"ros2\" (linearly implicit in the pad contact forces, 2nd order) or \"rosw\" (Rosenbrock-W ROS34PW2, 3rd order, error-controlled sub-steps inside each step; on the pads within 1e-6 m of fine RK4; docs/benchmarks.md)",
        optional: true,
    },
    opt("sim.seed", "", "seed of every noise stream (counter-based: sample k of stream s depends on (seed, s, k) only); omitted: 0"),
    opt("controller.rate", "Hz", "sampled-data control: tau held between instants k/rate, controller states by forward Euler; 1/rate a whole multiple of sim.dt; omitted: continuous"),
    opt("controller.object_law", "-", "how (M^, J^) learn: \"paper\" (eq. 17, tracking error; the default), \"composite\", \"memory\" or \"drem\" (filtered torque regression; docs/model.md)"),
    opt("controller.identification.filter", "1/s", "lambda_f of the regression filter lambda_f/(s + lambda_f); omitted: 20 (with controller.rate: <= rate)"),
    opt("controller.identification.forgetting", "1/s", "l >= 0: forgetting of the information integrals Q, r; omitted: 0 (the whole run)"),
    opt("controller.identification.arms", "-", "what of the arms is identified too: \"nominal\" (nothing), \"scale\" (one factor per arm; the default), \"proximal\" or \"all\" (base parameters; then M, J are not identifiable, docs/payload.md)"),
    opt("controller.identification.prior", "N^2 s", "w0 > 0: weight of the nominal model as a prior, P0^-1 = diag(w0 / theta0^2) (composite: on the arms' parameters; its P0 on (M, J) is controller.gains.gamma0); omitted: 1e-5"),
    opt("controller.identification.gain", "1/s", "memory: kappa (T kappa < 2), drem: gamma (T gamma < 2); omitted: 20, 50; composite has none"),
    opt("controller.identification.tracking", "", "k_t >= 0: weight of the tracking term Y0^T s0 (composite, memory); omitted: 1"),
    opt("controller.identification.regressor", "-", "the motion W is computed along: \"measured\" (the default) or \"planned\" (free of sensor noise and lag, off by the tracking error)"),
    opt("controller.identification.projection", "-", "keep (M^, J^) physically consistent (M > 0, 0 < J <= M R^2) by projection; omitted: true"),
    opt("controller.discretization", "-", "with controller.rate: \"euler\" (the law at t_k, held; the default) only: \"implicit\" is not validated yet and refused (docs/digital-control.md, The implicit design)"),
    opt("controller.adaptation.sigma", "", "sigma-modification (leakage): dW^/dt = Gamma (h xi^T - sigma W^)"),
    opt("controller.adaptation.sigma_switch", "", "M0: switching sigma, 0 for ||W^|| <= M0, ramps to sigma at 2 M0"),
    opt("controller.adaptation.e_modification", "", "nu of the e-modification: dW^/dt = Gamma (h xi^T - nu ||xi|| W^)"),
    opt("controller.adaptation.w_bound", "", "projection of W^ onto the Frobenius ball ||W^|| <= this (>= ||W^(0)||)"),
    opt("controller.adaptation.sigma0_min", "kg, kg m^2", "projection of (M^, J^) onto a box: lower faces, > 0"),
    opt("controller.adaptation.sigma0_max", "kg, kg m^2", "projection of (M^, J^) onto a box: upper faces"),
    opt("controller.adaptation.dead_zone", "", "d0: no adaptation while ||s|| <= d0"),
    opt("controller.adaptation.freeze_on_saturation", "-", "true: no adaptation in a control period in which a drive saturates"),
    opt("model.object.mass", "kg", "the controller's nominal object mass M^(0); omitted: object.mass / (1 + deviation)"),
    opt("model.object.inertia", "kg m^2", "the controller's nominal object inertia J^(0); omitted: the object's J / (1 + deviation)"),
    opt("model.arms.left.masses", "kg", "the controller's nominal link masses of arm 1, base to tip; omitted: the plant's / (1 + deviation)"),
    opt("model.arms.left.inertias", "kg m^2", "the controller's nominal link inertias of arm 1; omitted: the plant's / (1 + deviation)"),
    opt("model.arms.right.masses", "kg", "the controller's nominal link masses of arm 2; omitted: the plant's / (1 + deviation)"),
    opt("model.arms.right.inertias", "kg m^2", "the controller's nominal link inertias of arm 2; omitted: the plant's / (1 + deviation)"),
    opt("sensors.encoder_counts", "", "N, encoder counts per revolution: q quantised to 2 pi / N (needs controller.rate)"),
    opt("sensors.q_noise", "rad", "standard deviation of white noise added to each q before quantisation"),
    opt("sensors.velocity", "-", "\"exact\" or \"filtered\" (backward difference of measured q, first-order low-pass)"),
    opt("sensors.velocity_cutoff", "Hz", "cut-off of the velocity low-pass (needed by velocity = \"filtered\")"),
    opt("sensors.pose", "-", "object pose: \"exact\", \"kinematics\" (forward kinematics of the measured q, encoders only) or \"tracker\""),
    opt("sensors.tracker_noise", "m, m, rad", "tracker: noise standard deviation per axis"),
    opt("sensors.tracker_latency", "samples", "tracker: latency"),
    opt("sensors.delay", "samples", "delay of the whole measurement"),
    opt("actuators.torque_limit", "N m", "saturation of each drive (one number or six); the summary reports each joint's saturated fraction"),
    opt("actuators.rate_limit", "N m/s", "torque rate limit of each drive (one number or six)"),
    opt("actuators.time_constant", "s", "first-order drive lag"),
];

const fn opt(path: &'static str, unit: &'static str, meaning: &'static str) -> Key {
    Key { path, unit, meaning, optional: true }
}

/// True for a table that only optional keys live in (`sensors`, `controller.adaptation`).
pub fn is_optional_table(pattern: &str) -> bool {
    KEYS.iter().any(|k| k.optional && k.path.len() > pattern.len() && k.path.starts_with(pattern) && k.path.as_bytes()[pattern.len()] == b'.')
}

/// True for a key (in `[k]` form) the reference may leave out.
pub fn is_optional(pattern: &str) -> bool {
    KEYS.iter().any(|k| k.optional && k.path == pattern)
}

/// Every leaf of a TOML document as `(pattern, value)`: arrays of tables are
/// descended with `[k]`, so a per-link key appears once per link.
pub fn leaves(doc: &Value) -> Vec<(String, Value)> {
    fn go(v: &Value, path: &mut KeyPath, out: &mut Vec<(String, Value)>) {
        match v {
            Value::Table(t) => {
                for (k, x) in t {
                    path.0.push(Segment::Key(k.clone()));
                    go(x, path, out);
                    path.0.pop();
                }
            }
            Value::Array(a) if !a.is_empty() && a.iter().all(Value::is_table) => {
                for (i, x) in a.iter().enumerate() {
                    path.0.push(Segment::Index(i));
                    go(x, path, out);
                    path.0.pop();
                }
            }
            _ => out.push((path.pattern(), v.clone())),
        }
    }
    let mut out = Vec::new();
    go(doc, &mut KeyPath::default(), &mut out);
    out
}

/// The reference value of a key: one value, or one per link as a list.
pub fn default_of(key: &Key, leaves: &[(String, Value)]) -> String {
    let values: Vec<String> = leaves.iter().filter(|(p, _)| p == key.path).map(|(_, v)| v.to_string()).collect();
    match values.len() {
        0 if key.optional => "(computed)".into(),
        0 => "?".into(),
        1 => values[0].clone(),
        _ => format!("{} (per link)", values.join(" / ")),
    }
}

/// The table as text cells, one row per key: key, default, unit ("1" for a
/// pure number), meaning.
pub fn table() -> Vec<[String; 4]> {
    let reference = leaves(&reference_value());
    let unit = |k: &Key| if k.unit.is_empty() { "1".to_string() } else { k.unit.to_string() };
    KEYS.iter().map(|k| [k.path.to_string(), default_of(k, &reference), unit(k), k.meaning.to_string()]).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_key_of_the_reference_has_a_row_and_every_row_a_key() {
        let reference = leaves(&reference_value());
        let missing: Vec<&String> = reference.iter().map(|(p, _)| p).filter(|p| !KEYS.iter().any(|k| k.path == p.as_str())).collect();
        assert!(
            missing.is_empty(),
            "keys of Scenario::default() without a row in keys::KEYS (add one, from the doc comment in crates/dualarm/src/scenario.rs): {missing:?}"
        );
        let stale: Vec<&str> = KEYS.iter().filter(|k| !k.optional && !reference.iter().any(|(p, _)| p == k.path)).map(|k| k.path).collect();
        assert!(stale.is_empty(), "rows of keys::KEYS that the reference scenario does not have: {stale:?}");
    }

    #[test]
    fn paths_are_unique() {
        for (i, a) in KEYS.iter().enumerate() {
            assert!(KEYS[i + 1..].iter().all(|b| b.path != a.path), "duplicate row {}", a.path);
        }
    }
}
